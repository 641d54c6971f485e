#pragma once

namespace activesurf {

// SuiteSparse (UMFPACK, KLU) reuses its large blocks between factorisations.
//
// Every Jacobian's factorisation allocates UMFPACK's numeric object anew and frees the last
// one. Blocks that large come from fresh mmaps, so each factorisation page-faulted and zeroed
// all its memory again: 9 % of a level-3 doublet run in the kernel's fault handler alone
// (perf, docs/performance.md). SuiteSparse allocates through the function pointers of
// SuiteSparse_config; this installs ones that keep freed blocks of 1 MiB and more (up to
// 2 GiB in all) and hand them out again for requests they fit, so the next factorisation
// finds its memory mapped. Smaller blocks go straight to malloc. The functions are installed
// when the program starts (a static initialiser of this file, which SparseLU links in by
// calling this); it returns true once they are.
bool reuse_suitesparse_memory();

}  // namespace activesurf
