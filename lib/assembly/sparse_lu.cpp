#include "assembly/sparse_lu.hpp"

#include "assembly/suitesparse_memory.hpp"

#include <metis.h>
#include <suitesparse/umfpack.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace activesurf {

static_assert(sizeof(sunindextype) == sizeof(SuiteSparse_long), "UMFPACK's long API must match SUNDIALS' indices");

namespace {

[[noreturn]] void umfpack_failed(const char* call, int status) {
  const char* what = status == UMFPACK_ERROR_out_of_memory ? " (out of memory)" : "";
  throw std::runtime_error(std::string(call) + " failed with UMFPACK status " + std::to_string(status) + what);
}

}  // namespace

std::vector<std::int64_t> nested_dissection_ordering(const SparsePattern& p, const DofGroups& groups) {
  const int nv = static_cast<int>(groups.vertex_first_dof.size());
  std::vector<int> vertex_of(p.size, -1);
  for (int v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k) vertex_of[groups.vertex_first_dof[v] + k] = v;
  std::vector<idx_t> xadj(nv + 1, 0), adjncy;
  std::vector<int> stamp(nv, -1);
  for (int v = 0; v < nv; ++v) {
    const int row = groups.vertex_first_dof[v];
    for (auto k = p.row_ptr[row]; k < p.row_ptr[row + 1]; ++k) {
      const int w = vertex_of[p.cols[k]];
      if (w < 0 || w == v || stamp[w] == v) continue;
      stamp[w] = v;
      adjncy.push_back(w);
    }
    xadj[v + 1] = static_cast<idx_t>(adjncy.size());
  }
  std::vector<idx_t> perm(nv), iperm(nv);
  if (nv > 0) {
    idx_t n = nv, options[METIS_NOPTIONS];
    METIS_SetDefaultOptions(options);
    const int status = METIS_NodeND(&n, xadj.data(), adjncy.data(), nullptr, options, perm.data(), iperm.data());
    if (status != METIS_OK) throw std::runtime_error("METIS_NodeND failed with status " + std::to_string(status));
  }
  std::vector<std::int64_t> order;
  order.reserve(p.size);
  for (int v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k) order.push_back(groups.vertex_first_dof[perm[v]] + k);
  for (int d : groups.last) order.push_back(d);
  if (static_cast<int>(order.size()) != p.size)
    throw std::invalid_argument("nested_dissection_ordering: the groups do not cover the unknowns once each");
  return order;
}

SparseLU::SparseLU(const SparsePattern& pattern, std::vector<std::int64_t> ordering)
    : pattern_(pattern), ordering_(std::move(ordering)), size_(pattern.size), control_(UMFPACK_CONTROL) {
  if (static_cast<int>(ordering_.size()) != size_) throw std::invalid_argument("SparseLU: the ordering has the wrong size");
  if (!reuse_suitesparse_memory()) throw std::logic_error("SparseLU: SuiteSparse's allocator is not installed");
  umfpack_dl_defaults(control_.data());
  control_[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
  control_[UMFPACK_ORDERING] = UMFPACK_ORDERING_GIVEN;
  control_[UMFPACK_IRSTEP] = 0;  // Newton iterations correct what refinement would
  double info[UMFPACK_INFO];
  const int status = umfpack_dl_qsymbolic(size_, size_, pattern_.row_ptr.data(), pattern_.cols.data(), nullptr,
                                          ordering_.data(), &symbolic_, control_.data(), info);
  if (status != UMFPACK_OK) umfpack_failed("umfpack_dl_qsymbolic", status);
}

SparseLU::~SparseLU() {
  if (numeric_) umfpack_dl_free_numeric(&numeric_);
  if (symbolic_) umfpack_dl_free_symbolic(&symbolic_);
}

int SparseLU::factor(const double* values) {
  if (numeric_) umfpack_dl_free_numeric(&numeric_);
  double info[UMFPACK_INFO];
  const int status = umfpack_dl_numeric(pattern_.row_ptr.data(), pattern_.cols.data(), values, symbolic_, &numeric_,
                                        control_.data(), info);
  flops_ = info[UMFPACK_FLOPS];
  values_ = values;
  // The next factorisation (same pattern) starts with this one's peak memory, so UMFPACK
  // neither grows its block (reallocating and copying) nor compacts it on the way.
  const double peak = info[UMFPACK_VARIABLE_PEAK];
  if (peak > 0 && -control_[UMFPACK_ALLOC_INIT] < 1.05 * peak) control_[UMFPACK_ALLOC_INIT] = -1.05 * peak;
  if (status == UMFPACK_WARNING_singular_matrix) return 1;
  if (status != UMFPACK_OK) umfpack_failed("umfpack_dl_numeric", status);
  return 0;
}

void SparseLU::solve(const double* b, double* x) const {
  if (!numeric_) throw std::logic_error("SparseLU::solve before factor");
  double info[UMFPACK_INFO];
  // The factorised matrix is A^T (CSR read as CSC): solve its transposed system, A x = b.
  const int status = umfpack_dl_solve(UMFPACK_At, pattern_.row_ptr.data(), pattern_.cols.data(), values_, x, b,
                                      numeric_, control_.data(), info);
  if (status < 0) umfpack_failed("umfpack_dl_solve", status);
}

void reanalyse(std::unique_ptr<SparseLU>& lu, const SparsePattern& pattern, std::vector<std::int64_t> ordering) {
  if (lu) {
    lu.reset();
    release_suitesparse_cache();
  }
  lu = std::make_unique<SparseLU>(pattern, std::move(ordering));
}

}  // namespace activesurf
