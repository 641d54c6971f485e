#include "parallel/replicated_state_integrator.hpp"

#include <algorithm>


namespace activesurf {

ReplicatedStateIntegrator::ReplicatedStateIntegrator(MPI_Comm comm, const MechanicsSystem& system, IdaOptions options)
    : comm_(comm), system_(system), options_(options) {}

ReplicatedStateIntegrator::~ReplicatedStateIntegrator() = default;

void ReplicatedStateIntegrator::gather(const double* owned, std::vector<double>& whole) const {
  const DistributedSystem& d = *distributed_;
  std::vector<double> by_rank(system_.size());
  MPI_Allgatherv(owned, d.owned_size(), MPI_DOUBLE, by_rank.data(), counts_.data(), displacements_.data(), MPI_DOUBLE,
                 comm_);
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

void ReplicatedStateIntegrator::pull() {
  t_ = ida_->time();
  gather(ida_->state().data(), y_);
  gather(ida_->state_derivative().data(), yp_);
}

void ReplicatedStateIntegrator::initialize(double t0, const std::vector<double>& y0) {
  check_state_size(system_.layout(), y0.size(), "ReplicatedStateIntegrator::initialize: the initial state");
  if (ida_) banked_ += ida_->statistics();
  ida_.reset();
  // The system's current cells, models as they are now (a reparametrisation may have
  // changed a tension field), partitioned along its contact list.
  distributed_ = distribute_cells(comm_, system_);
  const std::vector<double> owned = owned_part(system_, *distributed_, y0.data());
  counts_.assign(distributed_->ranks(), 0);
  displacements_.assign(distributed_->ranks(), 0);
  for (int c = 0; c < distributed_->num_cells(); ++c) counts_[distributed_->owner(c)] += system_.cell(c).num_dofs();
  for (int r = 1; r < distributed_->ranks(); ++r) displacements_[r] = displacements_[r - 1] + counts_[r - 1];
  distributed_->update_contacts(owned.data(), true);
  ida_ = std::make_unique<DistributedIdaIntegrator>(*distributed_, options_);
  // Event 0: the distributed contact list's margin; then the caller's, on the whole state.
  std::vector<EventFunction> g;
  if (system_.has_adhesion()) g.push_back([this](const double* y) { return distributed_->contact_margin(y); });
  for (std::size_t k = 0; k < events_.size(); ++k)
    g.push_back([this, k](const double* y) {
      gather(y, scratch_);
      return events_[k](scratch_.data());
    });
  ida_->set_event_functions(std::move(g));
  ida_->initialize(t0, owned);
  pull();
}

bool ReplicatedStateIntegrator::advance_to(double t_out) {
  if (!ida_) throw SolverError("ReplicatedStateIntegrator::advance_to called before initialize");
  const int own = system_.has_adhesion() ? 1 : 0;
  while (ida_->advance_to(t_out)) {
    const std::vector<int> found = ida_->events_found();
    if (own && found[0] != 0) distributed_->update_contacts(ida_->state().data());
    if (std::any_of(found.begin() + own, found.end(), [](int f) { return f != 0; })) {
      pull();
      return true;
    }
  }
  pull();
  return false;
}

SolverStatistics ReplicatedStateIntegrator::statistics() const {
  SolverStatistics s = ida_ ? ida_->statistics() : SolverStatistics{};
  const double last = s.last_step;
  s += banked_;
  s.last_step = last;
  return s;
}

}  // namespace activesurf
