#include "parallel/distributed_cell_schwarz.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "parallel/neighbour_messages.hpp"

namespace activesurf {
namespace {

// Message tags of the three swaps (each uses its tag and the next).
constexpr int kRowsAsked = 11, kRowColumns = 13, kRowValues = 15;

}  // namespace

void DistributedCellSchwarz::build(DistributedSystem& system) {
  const MechanicsSystem& local = system.local();
  const SparsePattern& A = local.pattern();
  const std::vector<int>& first = local.layout().offsets;
  const int n = system.owned_size();
  const int owned_cells = static_cast<int>(system.owned_cells().size());
  neighbours_ = system.neighbour_ranks();
  const std::size_t nb = neighbours_.size();

  // Each owned cell's subdomain: her unknowns and every column her rows reach.
  subdomains_.clear();
  subdomains_.resize(owned_cells);
  std::vector<char> in(A.size, 0), needed(A.size, 0);
  for (int k = 0; k < owned_cells; ++k) {
    SchwarzSubdomain& s = subdomains_[k];
    for (int i = first[k]; i < first[k + 1]; ++i) in[i] = 1, s.dofs.push_back(i);
    for (int i = first[k]; i < first[k + 1]; ++i)
      for (sunindextype e = A.row_ptr[i]; e < A.row_ptr[i + 1]; ++e)
        if (const int j = static_cast<int>(A.cols[e]); !in[j]) in[j] = 1, s.dofs.push_back(j);
    for (int j : s.dofs) {
      in[j] = 0;
      if (j >= n) needed[j] = 1;
    }
    std::sort(s.dofs.begin(), s.dofs.end());
    s.own_first = static_cast<int>(std::lower_bound(s.dofs.begin(), s.dofs.end(), first[k]) - s.dofs.begin());
    s.own_count = first[k + 1] - first[k];
  }

  // Ask each ghost's owner for the rows of the ghost unknowns in our subdomains.
  auto neighbour_index = [&](int rank) {
    const auto at = std::lower_bound(neighbours_.begin(), neighbours_.end(), rank);
    if (at == neighbours_.end() || *at != rank)
      throw std::logic_error("DistributedCellSchwarz: a ghost of rank " + std::to_string(rank) + ", not a neighbour");
    return static_cast<std::size_t>(at - neighbours_.begin());
  };
  std::vector<std::vector<long>> asked(nb);
  std::vector<std::vector<int>> asked_local(nb);
  for (int j = n; j < A.size; ++j) {
    if (!needed[j]) continue;
    const long g = system.global_dof(j);
    const std::size_t k = neighbour_index(system.owner(system.cell_of_global_dof(g)));
    asked[k].push_back(g);
    asked_local[k].push_back(j);
  }
  const std::vector<std::vector<long>> asked_of_us = swap_with_neighbours(system.comm(), neighbours_, asked, kRowsAsked);

  // Answer with the rows' columns (global numbers), each row led by its length; keep where
  // their values are, to send them at every factorisation.
  rows_sent_.assign(nb, {});
  std::vector<std::vector<long>> columns(nb);
  for (std::size_t k = 0; k < nb; ++k)
    for (long g : asked_of_us[k]) {
      const int i = system.local_dof(g);
      if (i < 0 || i >= n)
        throw std::logic_error("DistributedCellSchwarz: rank " + std::to_string(neighbours_[k]) +
                               " asked for a row not owned here (global dof " + std::to_string(g) + ")");
      columns[k].push_back(static_cast<long>(A.row_ptr[i + 1] - A.row_ptr[i]));
      for (sunindextype e = A.row_ptr[i]; e < A.row_ptr[i + 1]; ++e) {
        columns[k].push_back(system.global_dof(static_cast<int>(A.cols[e])));
        rows_sent_[k].push_back(e);
      }
    }
  const std::vector<std::vector<long>> received = swap_with_neighbours(system.comm(), neighbours_, columns, kRowColumns);

  // The fetched rows in local columns (-1: a cell not held here, so in no subdomain), their
  // values to follow the local ones in values_, neighbour by neighbour.
  std::vector<std::vector<std::pair<int, std::size_t>>> fetched(A.size - n);
  std::size_t at = static_cast<std::size_t>(A.nnz());
  for (std::size_t k = 0; k < nb; ++k) {
    std::size_t pos = 0;
    for (int j : asked_local[k]) {
      if (pos >= received[k].size()) throw std::logic_error("DistributedCellSchwarz: a short answer");
      const long length = received[k][pos++];
      if (length < 0 || pos + static_cast<std::size_t>(length) > received[k].size())
        throw std::logic_error("DistributedCellSchwarz: a short answer");
      for (long t = 0; t < length; ++t) fetched[j - n].push_back({system.local_dof(received[k][pos++]), at++});
    }
  }
  values_.resize(at);

  // Each subdomain's matrix A[S, S]: owned rows from the local pattern, ghost rows fetched.
  std::vector<int> position(A.size, -1);
  for (int k = 0; k < owned_cells; ++k) {
    SchwarzSubdomain& s = subdomains_[k];
    const int size = static_cast<int>(s.dofs.size());
    for (int l = 0; l < size; ++l) position[s.dofs[l]] = l;
    s.pattern.size = size;
    s.pattern.row_ptr.assign(1, 0);
    DofGroups groups;
    std::vector<std::pair<int, std::size_t>> row;
    for (int l = 0; l < size; ++l) {
      const int i = s.dofs[l];
      row.clear();
      if (i < n) {
        for (sunindextype e = A.row_ptr[i]; e < A.row_ptr[i + 1]; ++e)
          if (const int c = position[A.cols[e]]; c >= 0) row.push_back({c, static_cast<std::size_t>(e)});
      } else {
        for (const auto& [col, source] : fetched[i - n])
          if (col >= 0 && position[col] >= 0) row.push_back({position[col], source});
      }
      std::sort(row.begin(), row.end());
      for (const auto& [c, source] : row) {
        s.pattern.cols.push_back(c);
        s.source.push_back(source);
      }
      s.pattern.row_ptr.push_back(static_cast<sunindextype>(s.pattern.cols.size()));
      // A vertex's three unknowns enter together; pressures last (as OverlappingCellBlocks).
      const int cell = static_cast<int>(std::upper_bound(first.begin(), first.end(), i) - first.begin()) - 1;
      if (i == local.pressure_dof(cell)) groups.last.push_back(l);
      else if ((i - first[cell]) % 3 == 0) groups.vertex_first_dof.push_back(l);
    }
    for (int j : s.dofs) position[j] = -1;
    s.prepare(groups);
  }
}

bool DistributedCellSchwarz::factor(DistributedSystem& system, const std::vector<double>& values) {
  system_ = &system;
  const MechanicsSystem& local = system.local();
  // A neighbour's new pattern changes what it asks of us: rebuild everywhere together.
  int changed = pattern_of_ != local.block_pattern() ? 1 : 0;
  check_mpi(MPI_Allreduce(MPI_IN_PLACE, &changed, 1, MPI_INT, MPI_MAX, system.comm()), "MPI_Allreduce (pattern changed)");
  if (changed) {
    pattern_of_ = local.block_pattern();
    build(system);
  }
  if (values.size() != static_cast<std::size_t>(local.pattern().nnz()))
    throw std::logic_error("DistributedCellSchwarz::factor: values of another pattern");
  std::vector<std::vector<double>> out(neighbours_.size());
  for (std::size_t k = 0; k < neighbours_.size(); ++k)
    for (sunindextype e : rows_sent_[k]) out[k].push_back(values[e]);
  const std::vector<std::vector<double>> in = swap_with_neighbours(system.comm(), neighbours_, out, kRowValues);
  std::copy(values.begin(), values.end(), values_.begin());
  std::size_t at = values.size();
  for (const std::vector<double>& v : in) {
    if (at + v.size() > values_.size()) throw std::logic_error("DistributedCellSchwarz: more row values than asked for");
    at = static_cast<std::size_t>(std::copy(v.begin(), v.end(), values_.begin() + static_cast<long>(at)) - values_.begin());
  }
  if (at != values_.size()) throw std::logic_error("DistributedCellSchwarz: fewer row values than asked for");
  bool ok = true;
  for (SchwarzSubdomain& s : subdomains_)
    if (!s.factor(values_.data())) ok = false;
  return ok;
}

void DistributedCellSchwarz::solve(const double* r, double* z) const {
  system_->exchange_ghosts(r, r_local_);
  // Local dofs: the owned ones come first, so a cell's own unknowns index z directly.
  for (const SchwarzSubdomain& s : subdomains_) s.solve(r_local_.data(), z);
}

}  // namespace activesurf
