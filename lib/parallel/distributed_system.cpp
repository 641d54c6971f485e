#include "parallel/distributed_system.hpp"

#include "parallel/cell_partition.hpp"
#include "parallel/mpi_check.hpp"

#include <algorithm>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

namespace activesurf {

DistributedSystem::DistributedSystem(MPI_Comm comm, std::vector<CellModel> cells, std::vector<int> owners,
                                     std::optional<AdhesionModel> adhesion)
    : comm_(comm), cells_(std::move(cells)), owners_(std::move(owners)), adhesion_(std::move(adhesion)) {
  check_mpi(MPI_Comm_rank(comm_, &rank_), "MPI_Comm_rank");
  check_mpi(MPI_Comm_size(comm_, &ranks_), "MPI_Comm_size");
  if (owners_.size() != cells_.size())
    throw std::invalid_argument("DistributedSystem: " + std::to_string(owners_.size()) + " owners for " +
                                std::to_string(cells_.size()) + " cells");
  global_first_.push_back(0);
  for (int c = 0; c < num_cells(); ++c) {
    if (owners_[c] < 0 || owners_[c] >= ranks_)
      throw std::invalid_argument("DistributedSystem: cell " + std::to_string(c) + " is owned by rank " +
                                  std::to_string(owners_[c]) + " of " + std::to_string(ranks_));
    global_size_ += cells_[c].num_dofs();
    global_first_.push_back(global_size_);
    if (owners_[c] == rank_) {
      owned_.push_back(c);
      owned_size_ += cells_[c].num_dofs();
    }
  }
  rebuild_local();
}

DistributedSystem::~DistributedSystem() = default;

void DistributedSystem::rebuild_local() {
  local_ = std::make_unique<MechanicsSystem>(adhesion_);
  for (int c : owned_) local_->add_cell(cells_[c]);
  for (int c : ghosts_) local_->add_cell(cells_[c]);
  local_->set_evaluated_cells(static_cast<int>(owned_.size()));
  contacts_built_ = false;
}

std::vector<double> DistributedSystem::differential_mask() const {
  std::vector<double> mask = local_->differential_mask();
  mask.resize(owned_size_);
  return mask;
}

void DistributedSystem::choose_ghosts(const double* y) {
  // Every cell's box as (-min, max) per axis, -inf where another rank owns it: one MAX
  // reduction gives every rank every box.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> boxes(6 * static_cast<std::size_t>(num_cells()), -inf);
  for (std::size_t k = 0; k < owned_.size(); ++k) {
    const int c = owned_[k];
    const double* X = y + owned_offset(static_cast<int>(k));
    double* b = &boxes[6 * c];
    for (int a = 0; a < cells_[c].num_vertices(); ++a)
      for (int d = 0; d < 3; ++d) {
        b[d] = std::max(b[d], -X[3 * a + d]);
        b[3 + d] = std::max(b[3 + d], X[3 * a + d]);
      }
  }
  check_mpi(MPI_Allreduce(MPI_IN_PLACE, boxes.data(), static_cast<int>(boxes.size()), MPI_DOUBLE, MPI_MAX, comm_),
            "MPI_Allreduce (cell boxes)");
  const double radius = adhesion_->term.potential().cutoff() + adhesion_->skin;
  auto near = [&](int i, int j) {
    for (int d = 0; d < 3; ++d)
      if (-boxes[6 * i + d] - radius > boxes[6 * j + 3 + d] || -boxes[6 * j + d] - radius > boxes[6 * i + 3 + d])
        return false;
    return true;
  };
  // Ghosts: other ranks' cells near one of ours. Sends: ours near one of rank p's cells. The
  // relation is symmetric and every rank sees every box, so both sides agree without asking.
  ghosts_.clear();
  std::vector<std::vector<int>> sends(ranks_), receives(ranks_);
  for (int j = 0; j < num_cells(); ++j) {
    if (owners_[j] == rank_) continue;
    bool needed = false;
    for (int i : owned_) {
      if (!near(i, j)) continue;
      needed = true;
      std::vector<int>& s = sends[owners_[j]];
      if (std::find(s.begin(), s.end(), i) == s.end()) s.push_back(i);
    }
    if (needed) {
      ghosts_.push_back(j);
      receives[owners_[j]].push_back(j);
    }
  }
  plan_ = {};
  for (int p = 0; p < ranks_; ++p) {
    if (sends[p].empty() && receives[p].empty()) continue;
    std::sort(sends[p].begin(), sends[p].end());
    Neighbour& n = plan_.emplace_back();
    n.rank = p;
    n.send = sends[p];
    n.receive = receives[p];
  }
}

void DistributedSystem::locate_plan() {
  const int n_owned = static_cast<int>(owned_.size());
  auto run = [&](int cell) {  // (first local dof, dofs) of a cell in the local system
    const int at = owners_[cell] == rank_
                       ? static_cast<int>(std::lower_bound(owned_.begin(), owned_.end(), cell) - owned_.begin())
                       : n_owned + static_cast<int>(std::lower_bound(ghosts_.begin(), ghosts_.end(), cell) - ghosts_.begin());
    return std::pair{local_->first_dof(at), cells_[cell].num_dofs()};
  };
  for (Neighbour& n : plan_) {
    n.send_runs.clear();
    n.receive_runs.clear();
    int out = 0, in = 0;
    for (int c : n.send) out += n.send_runs.emplace_back(run(c)).second;
    for (int c : n.receive) in += n.receive_runs.emplace_back(run(c)).second;
    n.out.resize(out);
    n.in.resize(in);
  }
}

void DistributedSystem::exchange(const double* owned, std::vector<double>& local) {
  local.resize(local_->size());
  std::copy(owned, owned + owned_size_, local.begin());
  std::vector<MPI_Request> requests(2 * plan_.size());
  for (std::size_t k = 0; k < plan_.size(); ++k)
    check_mpi(MPI_Irecv(plan_[k].in.data(), static_cast<int>(plan_[k].in.size()), MPI_DOUBLE, plan_[k].rank, 0, comm_,
                        &requests[k]),
              "MPI_Irecv");
  for (std::size_t k = 0; k < plan_.size(); ++k) {
    Neighbour& n = plan_[k];
    std::size_t at = 0;
    for (const auto& [first, dofs] : n.send_runs) {
      std::copy(owned + first, owned + first + dofs, n.out.begin() + at);  // sent cells are owned
      at += dofs;
    }
    check_mpi(MPI_Isend(n.out.data(), static_cast<int>(n.out.size()), MPI_DOUBLE, n.rank, 0, comm_,
                        &requests[plan_.size() + k]),
              "MPI_Isend");
  }
  check_mpi(MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE), "MPI_Waitall");
  for (const Neighbour& n : plan_) {
    std::size_t at = 0;
    for (const auto& [first, dofs] : n.receive_runs) {
      std::copy(n.in.begin() + at, n.in.begin() + at + dofs, local.begin() + first);
      at += dofs;
    }
  }
}

void DistributedSystem::local_state(const double* y, const double* ydot) {
  exchange(y, y_local_);
  ydot_local_.assign(local_->size(), 0.0);  // ghosts' rates are not needed: their terms are not evaluated
  std::copy(ydot, ydot + owned_size_, ydot_local_.begin());
}

double DistributedSystem::contact_margin(const double* y) {
  double margin = 1.0;
  if (adhesion_ && contacts_built_) {
    exchange(y, y_local_);
    margin = local_->contact_margin(y_local_.data());
  }
  check_mpi(MPI_Allreduce(MPI_IN_PLACE, &margin, 1, MPI_DOUBLE, MPI_MIN, comm_), "MPI_Allreduce (contact margin)");
  return margin;
}

bool DistributedSystem::update_contacts(const double* y, bool force) {
  if (!adhesion_) return false;
  // Every rank decides the same way: contacts_built_ changes on all ranks together, and the
  // margin is the global one.
  if (!force && contacts_built_ && contact_margin(y) > 0.05 * adhesion_->skin) return false;
  PreviousPattern pattern_before{pattern_epoch_, local_->block_pattern(), global_dofs_of_local()};
  const std::vector<int> before = ghosts_;
  choose_ghosts(y);
  const bool rebuilt = ghosts_ != before;
  if (rebuilt) rebuild_local();
  locate_plan();
  exchange(y, y_local_);
  const bool changed = local_->update_contacts(y_local_.data(), true);
  contacts_built_ = true;
  if (!(rebuilt || changed)) return false;
  ++pattern_epoch_;
  previous_ = std::move(pattern_before);
  return true;
}

std::vector<long> DistributedSystem::global_dofs_of_local() const {
  std::vector<long> global(local_->size());
  const int n_owned = static_cast<int>(owned_.size());
  for (int k = 0; k < local_->num_cells(); ++k) {
    const int cell = k < n_owned ? owned_[k] : ghosts_[k - n_owned];
    for (int j = 0; j < cells_[cell].num_dofs(); ++j) global[local_->first_dof(k) + j] = global_first_[cell] + j;
  }
  return global;
}

bool DistributedSystem::carry_over(long epoch, std::initializer_list<std::vector<double>*> matrices) {
  if (epoch == pattern_epoch_) return true;
  const PreviousPattern old = std::move(previous_);
  previous_ = {};
  if (old.epoch != epoch || epoch + 1 != pattern_epoch_ || !old.pattern) return false;
  const SparsePattern& before = old.pattern->global();
  for (const std::vector<double>* m : matrices)
    if (static_cast<sunindextype>(m->size()) != before.nnz())
      throw std::logic_error("DistributedSystem::carry_over: values of another pattern than the one of epoch " +
                             std::to_string(epoch));
  // Local columns run over the owned cells, then the ghosts, each in increasing cell index:
  // in the global numbering a row is two increasing runs (owned, then ghosts), in the old
  // pattern as in the new, and the owned dofs are the same. Each run is merged with its own.
  const SparsePattern& p = local_->pattern();
  const std::vector<long> global = global_dofs_of_local();
  const auto ghosts_from = [&](const SparsePattern& q, int i) {
    return std::lower_bound(q.cols.begin() + q.row_ptr[i], q.cols.begin() + q.row_ptr[i + 1], owned_size_) -
           q.cols.begin();
  };
  std::vector<sunindextype> split(owned_size_), split_old(owned_size_);
  for (int i = 0; i < owned_size_; ++i) split[i] = ghosts_from(p, i), split_old[i] = ghosts_from(before, i);
  for (std::vector<double>* m : matrices) {
    std::vector<double> carried(p.nnz(), 0.0);
    auto merge = [&](sunindextype e, sunindextype e_end, sunindextype o, sunindextype o_end) {
      while (e < e_end && o < o_end) {
        const long g = global[p.cols[e]], g_old = old.global_dofs[before.cols[o]];
        if (g == g_old) carried[e++] = (*m)[o++];
        else if (g < g_old) ++e;
        else ++o;
      }
    };
    for (int i = 0; i < owned_size_; ++i) {
      merge(p.row_ptr[i], split[i], before.row_ptr[i], split_old[i]);
      merge(split[i], p.row_ptr[i + 1], split_old[i], before.row_ptr[i + 1]);
    }
    *m = std::move(carried);
  }
  return true;
}

void DistributedSystem::residual(double t, const double* y, const double* ydot, double* F) {
  local_state(y, ydot);
  F_local_.assign(local_->size(), 0.0);
  local_->residual(t, y_local_.data(), ydot_local_.data(), F_local_.data());
  std::copy(F_local_.begin(), F_local_.begin() + owned_size_, F);
}

void DistributedSystem::matrix(double t, const double* y, const double* ydot, double alpha, double beta,
                               std::vector<double>& values) {
  local_state(y, ydot);
  values.assign(local_->pattern().nnz(), 0.0);
  local_->matrix(t, y_local_.data(), ydot_local_.data(), alpha, beta, values.data());
}

void DistributedSystem::step_residual(double t, const double* u, const std::vector<IncrementalDissipation>& phi,
                                      double* G) {
  exchange(u, y_local_);
  F_local_.assign(local_->size(), 0.0);
  local_->step_residual(t, y_local_.data(), phi, F_local_.data());
  std::copy(F_local_.begin(), F_local_.begin() + owned_size_, G);
}

void DistributedSystem::step_matrix(double t, const double* u, const std::vector<IncrementalDissipation>& phi,
                                    std::vector<double>& values) {
  exchange(u, y_local_);
  values.assign(local_->pattern().nnz(), 0.0);
  local_->step_matrix(t, y_local_.data(), phi, values.data());
}

void DistributedSystem::multiply(const std::vector<double>& A, const std::vector<double>* B, double c, const double* v,
                                 double* w) {
  exchange(v, v_local_);
  const SparsePattern& p = local_->pattern();
  const std::size_t nnz = p.nnz();
  if (A.size() != nnz || (B && B->size() != nnz))
    throw std::logic_error("DistributedSystem::multiply: a matrix of another pattern");
  for (int i = 0; i < owned_size_; ++i) {
    double sum = 0;
    if (B) {
      for (auto e = p.row_ptr[i]; e < p.row_ptr[i + 1]; ++e) sum += (A[e] + c * (*B)[e]) * v_local_[p.cols[e]];
    } else {
      for (auto e = p.row_ptr[i]; e < p.row_ptr[i + 1]; ++e) sum += A[e] * v_local_[p.cols[e]];
    }
    w[i] = sum;
  }
}

std::vector<int> DistributedSystem::owned_pressure_dofs() const {
  std::vector<int> dofs;
  for (std::size_t k = 0; k < owned_.size(); ++k)
    if (const int p = local_->pressure_dof(static_cast<int>(k)); p >= 0) dofs.push_back(p);
  return dofs;
}

int DistributedSystem::cell_of_global_dof(long global) const {
  if (global < 0 || global >= global_size_)
    throw std::out_of_range("DistributedSystem: global dof " + std::to_string(global) + " of " +
                            std::to_string(global_size_));
  return static_cast<int>(std::upper_bound(global_first_.begin(), global_first_.end(), global) - global_first_.begin()) - 1;
}

long DistributedSystem::global_dof(int local) const {
  const auto& first = local_->layout().offsets;
  const int k = static_cast<int>(std::upper_bound(first.begin(), first.end(), local) - first.begin()) - 1;
  const int n_owned = static_cast<int>(owned_.size());
  const int cell = k < n_owned ? owned_[k] : ghosts_[k - n_owned];
  return global_first_[cell] + (local - first[k]);
}

int DistributedSystem::local_dof(long global) const {
  const int cell = cell_of_global_dof(global);
  const int offset = static_cast<int>(global - global_first_[cell]);
  const int n_owned = static_cast<int>(owned_.size());
  if (owners_[cell] == rank_)
    return local_->first_dof(static_cast<int>(std::lower_bound(owned_.begin(), owned_.end(), cell) - owned_.begin())) + offset;
  const auto g = std::lower_bound(ghosts_.begin(), ghosts_.end(), cell);
  if (g == ghosts_.end() || *g != cell) return -1;
  return local_->first_dof(n_owned + static_cast<int>(g - ghosts_.begin())) + offset;
}

std::vector<int> DistributedSystem::neighbour_ranks() const {
  std::vector<int> ranks;
  for (const Neighbour& n : plan_) ranks.push_back(n.rank);
  return ranks;
}

CellGraph cell_graph(const MechanicsSystem& whole) {
  CellGraph g;
  for (int c = 0; c < whole.num_cells(); ++c) g.weights.push_back(whole.cell(c).num_vertices());
  std::set<std::pair<int, int>> pairs;
  for (const auto& p : whole.contacts())
    if (p.cell_i != p.cell_j) pairs.insert({p.cell_i, p.cell_j});  // self-contacts join no two cells
  g.contacts.assign(pairs.begin(), pairs.end());
  return g;
}

std::vector<int> partition_along_contacts(const MechanicsSystem& whole, int ranks) {
  const CellGraph g = cell_graph(whole);
  return partition_cells(g.weights, g.contacts, ranks);
}

std::unique_ptr<DistributedSystem> distribute_cells(MPI_Comm comm, const MechanicsSystem& whole,
                                                    std::vector<int> owners) {
  std::vector<CellModel> models;
  for (int c = 0; c < whole.num_cells(); ++c) models.push_back(whole.cell(c));
  return std::make_unique<DistributedSystem>(comm, std::move(models), std::move(owners), whole.adhesion_model());
}

std::unique_ptr<DistributedSystem> distribute_cells(MPI_Comm comm, const MechanicsSystem& whole) {
  int ranks = 1;
  check_mpi(MPI_Comm_size(comm, &ranks), "MPI_Comm_size");
  return distribute_cells(comm, whole, partition_along_contacts(whole, ranks));
}

std::vector<double> owned_part(const MechanicsSystem& whole, const DistributedSystem& d, const double* full) {
  std::vector<double> out;
  for (int c : d.owned_cells())
    out.insert(out.end(), full + whole.first_dof(c), full + whole.first_dof(c) + whole.cell(c).num_dofs());
  return out;
}

std::vector<double> local_part(const MechanicsSystem& whole, const DistributedSystem& d, const double* full) {
  std::vector<double> out = owned_part(whole, d, full);
  for (int c : d.ghost_cells())
    out.insert(out.end(), full + whole.first_dof(c), full + whole.first_dof(c) + whole.cell(c).num_dofs());
  return out;
}

double on_owned_cells(const DistributedSystem& d, const CellEventFunction& f, const double* owned) {
  double largest = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < d.owned_cells().size(); ++k)
    largest = std::max(largest, f.measure(d.owned_cells()[k], owned + d.owned_offset(static_cast<int>(k))));
  check_mpi(MPI_Allreduce(MPI_IN_PLACE, &largest, 1, MPI_DOUBLE, MPI_MAX, d.comm()), "MPI_Allreduce (an event function)");
  return f.bound - largest;
}

}  // namespace activesurf
