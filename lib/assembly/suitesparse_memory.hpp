#pragma once
#include <cstddef>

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

// Gives the cached blocks back to malloc: where a new structure is analysed, the last
// structure's blocks would sit in the cache beside the new factors' (sized anew, they do not
// fit the requests).
void release_suitesparse_cache();
// The bytes of the blocks held in the cache now.
std::size_t suitesparse_cached_bytes();

}  // namespace activesurf
