#pragma once
#include <string>
#include <vector>

#include "integrators/semi_implicit_euler.hpp"
#include "parallel/distributed_integrator.hpp"
#include "parallel/owned_preconditioner.hpp"

namespace activesurf {

// The paper's semi-implicit Euler reference scheme (SemiImplicitEuler: fixed dt, one
// nonlinear solve per step for (X^{n+1}, P^{n+1})) on cells distributed over MPI ranks: the
// unknowns are a parallel N_Vector, KINSOL's Newton systems are solved by GMRES whose products
// are the exact assembled step Jacobian (owned rows times owned and ghost columns) and whose
// preconditioner is factorised per rank (OwnedPreconditioner, as for DistributedIdaIntegrator).
// The step Jacobian is assembled again at every Newton iteration (KINSetMaxSetupCalls 1), so
// the iteration is Newton's own: converged to the same tolerance, the steps equal the serial
// scheme's. Event functions are checked after every step on every rank (their values are
// global: the caller reduces them).
class DistributedEuler : public DistributedIntegrator {
 public:
  DistributedEuler(DistributedSystem& system, EulerOptions options);
  ~DistributedEuler() override;
  DistributedEuler(const DistributedEuler&) = delete;
  DistributedEuler& operator=(const DistributedEuler&) = delete;

  // y0: this rank's owned vector; starts from the instantaneous flow's pressures and rates.
  void initialize(double t0, const std::vector<double>& y0) override;
  bool advance_to(double t_out) override;
  void set_event_functions(std::vector<EventFunction> g) override { events_ = std::move(g); }
  double time() const override { return t_; }
  const std::vector<double>& state() const override { return y_; }
  // Backward difference of the last step (zero for pressures).
  const std::vector<double>& state_derivative() const override { return yp_; }
  // Global counters (the same on every rank); jacobian_evaluations counts step-Jacobian
  // assemblies, linear_iterations GMRES's.
  SolverStatistics statistics() const override { return stats_; }
  std::vector<int> events_found() const override { return found_; }

 private:
  void step(double dt);
  void check(int code, const char* call, double t) const;
  void free_memory();
  static int residual(N_Vector u, N_Vector G, void* self);
  static int preconditioner_setup(N_Vector u, N_Vector, N_Vector, N_Vector, void* self);
  static int preconditioner_solve(N_Vector, N_Vector, N_Vector, N_Vector, N_Vector v, void* self);
  static int jacobian_times(N_Vector v, N_Vector Jv, N_Vector u, sunbooleantype* new_u, void* self);

  DistributedSystem& system_;
  EulerOptions options_;
  MPI_Comm comm_;
  SUNContext ctx_ = nullptr;
  N_Vector u_ = nullptr, scale_ = nullptr;
  SUNLinearSolver gmres_ = nullptr;
  void* kin_ = nullptr;
  std::vector<IncrementalDissipation> dissipation_;  // one per owned cell: step-n geometry
  std::vector<double> jacobian_;                     // the step Jacobian, local pattern values
  std::vector<double> rhs_;                          // the preconditioner's input (KINSOL solves in place)
  OwnedPreconditioner blocks_;
  double t_ = 0, t_next_ = 0;
  std::vector<double> y_, yp_;
  SolverStatistics stats_;
  std::vector<EventFunction> events_;
  std::vector<int> found_;
  std::string callback_error_, sundials_message_;
};

}  // namespace activesurf
