#include "parallel/replicated_state_integrator.hpp"

#include <algorithm>

#include "assembly/sundials_support.hpp"  // SolverError
#include "parallel/cell_partition.hpp"
#include "parallel/mpi_check.hpp"

namespace activesurf {

ReplicatedStateIntegrator::ReplicatedStateIntegrator(MPI_Comm comm, const MechanicsSystem& system,
                                                     Factory make_integrator)
    : comm_(comm), system_(system), make_integrator_(std::move(make_integrator)) {}

ReplicatedStateIntegrator::~ReplicatedStateIntegrator() = default;

void ReplicatedStateIntegrator::gather(const double* owned, std::vector<double>& whole) const {
  const DistributedSystem& d = *distributed_;
  std::vector<double> by_rank(system_.size());
  check_mpi(MPI_Allgatherv(owned, d.owned_size(), MPI_DOUBLE, by_rank.data(), counts_.data(), displacements_.data(),
                           MPI_DOUBLE, comm_),
            "MPI_Allgatherv (the whole state)");
  // Rank r's part holds its cells in increasing index: put each at its place in the layout.
  whole.resize(system_.size());
  std::vector<int> at = displacements_;
  for (int c = 0; c < d.num_cells(); ++c) {
    const int n = system_.cell(c).num_dofs();
    int& from = at[d.owner(c)];
    std::copy(by_rank.begin() + from, by_rank.begin() + from + n, whole.begin() + system_.first_dof(c));
    from += n;
  }
}

void ReplicatedStateIntegrator::set_event_functions(std::vector<EventFunction> g) {
  events_ = std::move(g);
  cell_events_.clear();
}

void ReplicatedStateIntegrator::set_cell_event_functions(const MechanicsSystem& system,
                                                         const std::vector<CellEventFunction>& g) {
  if (&system != &system_)
    throw SolverError("ReplicatedStateIntegrator: cell event functions of another system than the one integrated");
  cell_events_ = g;
  events_.clear();
}

void ReplicatedStateIntegrator::pull() {
  t_ = inner_->time();
  gather(inner_->state().data(), y_);
  gather(inner_->state_derivative().data(), yp_);
}

void ReplicatedStateIntegrator::initialize(double t0, const std::vector<double>& y0) {
  check_state_size(system_.layout(), y0.size(), "ReplicatedStateIntegrator::initialize: the initial state");
  int ranks = 1;
  check_mpi(MPI_Comm_size(comm_, &ranks), "MPI_Comm_size");
  start(t0, y0, partition_along_contacts(system_, ranks));
}

void ReplicatedStateIntegrator::start(double t0, const std::vector<double>& y0, std::vector<int> owners) {
  if (inner_) banked_ += inner_->statistics();
  inner_.reset();
  // The system's current cells, models as they are now (a reparametrisation may have
  // changed a tension field).
  distributed_ = distribute_cells(comm_, system_, std::move(owners));
  contacts_checked_ = system_.pattern_version();
  const std::vector<double> owned = owned_part(system_, *distributed_, y0.data());
  counts_.assign(distributed_->ranks(), 0);
  displacements_.assign(distributed_->ranks(), 0);
  for (int c = 0; c < distributed_->num_cells(); ++c) counts_[distributed_->owner(c)] += system_.cell(c).num_dofs();
  for (int r = 1; r < distributed_->ranks(); ++r) displacements_[r] = displacements_[r - 1] + counts_[r - 1];
  distributed_->update_contacts(owned.data(), true);
  inner_ = make_integrator_(*distributed_);
  // Event 0: the distributed contact list's margin; then the caller's, on the whole state.
  std::vector<EventFunction> g;
  if (system_.has_adhesion()) g.push_back([this](const double* y) { return distributed_->contact_margin(y); });
  for (std::size_t k = 0; k < cell_events_.size(); ++k)
    g.push_back([this, k](const double* y) { return on_owned_cells(*distributed_, cell_events_[k], y); });
  for (std::size_t k = 0; k < events_.size(); ++k)
    g.push_back([this, k](const double* y) {
      gather(y, scratch_);
      return events_[k](scratch_.data());
    });
  inner_->set_event_functions(std::move(g));
  inner_->initialize(t0, owned);
  pull();
}

bool ReplicatedStateIntegrator::rebalance() {
  // The whole system's contact list is the same on every rank (replicated state, the same
  // search), so every rank takes the same decision without asking the others.
  if (system_.pattern_version() == contacts_checked_) return false;
  contacts_checked_ = system_.pattern_version();
  const CellGraph g = cell_graph(system_);
  std::vector<int> owners(distributed_->num_cells());
  for (int c = 0; c < distributed_->num_cells(); ++c) owners[c] = distributed_->owner(c);
  std::optional<std::vector<int>> better = better_partition(owners, g.weights, g.contacts, distributed_->ranks());
  if (!better) return false;
  start(t_, y_, std::move(*better));
  ++repartitions_;
  return true;
}

bool ReplicatedStateIntegrator::advance_to(double t_out) {
  if (!inner_) throw SolverError("ReplicatedStateIntegrator::advance_to called before initialize");
  rebalance();
  const int own = system_.has_adhesion() ? 1 : 0;
  while (inner_->advance_to(t_out)) {
    const std::vector<int> found = inner_->events_found();
    if (own && found[0] != 0) distributed_->update_contacts(inner_->state().data());
    if (std::any_of(found.begin() + own, found.end(), [](int f) { return f != 0; })) {
      pull();
      return true;
    }
  }
  pull();
  return false;
}

SolverStatistics ReplicatedStateIntegrator::statistics() const {
  SolverStatistics s = inner_ ? inner_->statistics() : SolverStatistics{};
  const double last = s.last_step;
  s += banked_;
  s.last_step = last;
  return s;
}

}  // namespace activesurf
