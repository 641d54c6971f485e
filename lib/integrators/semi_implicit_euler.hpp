#pragma once
#include <functional>
#include <memory>
#include <vector>

#include "assembly/linear_solvers.hpp"
#include "assembly/mechanics_system.hpp"
#include "assembly/sundials_support.hpp"
#include "integrators/integrator.hpp"

namespace activesurf {

struct EulerOptions {
  double dt = 0.01;
  double newton_tolerance = 1e-10;  // max-norm of the step residual
  long max_newton_iterations = 50;
  LinearSolverOptions linear_solver{};
};

// Adds one KINSol call's counters (KINSOL restarts them with every call) to `s` as an Euler
// step of size dt; `setups` is the call's Jacobian assemblies (KINGetNumJacEvals with a
// matrix, KINGetNumPrecEvals matrix-free), each followed by one factorisation. Throws
// SolverError naming the getter that failed.
void add_euler_step_counters(void* kin, long setups, double dt, SolverStatistics& s);

// The Newton settings both Euler integrators give KINSOL: a new Jacobian every iteration
// (exact Newton), the options' residual tolerance and iteration limit.
void apply_euler_newton_options(void* kin, const EulerOptions& options);

// The fixed-step loop both Euler integrators run: steps of dt (the last one shorter, to land
// on t_out) from t, stopping after a step in which an event function fell through zero
// (found[k] = -1 for those, as IDA's root info, when found is given). step(h) advances the
// state y and t by h. Returns true on an event; otherwise t = t_out.
bool advance_in_fixed_steps(double& t, double t_out, double dt, const std::vector<Integrator::EventFunction>& events,
                            const std::vector<double>& y, const std::function<void(double)>& step,
                            std::vector<int>* found = nullptr);

// The paper's reference scheme (Eqs. 12-15): fixed dt; per step one nonlinear solve for
// (X^{n+1}, P^{n+1}) of  d(Phi + E)/dX - P grad V = 0,  V(X) = V0(t^{n+1})  (position-level
// volume constraint), with Phi the incremental dissipation of step n (the system's step
// form: the same energy and pair terms as IDA's residual). KINSOL, exact Newton
// (KINSetMaxSetupCalls 1: a fresh exact Jacobian every iteration), with the linear solver of
// the options. Output times that are not multiples of dt end with one shorter step. Like
// IdaIntegrator, initialize() rebuilds everything sized by the layout when cells changed.
class SemiImplicitEuler : public Integrator {
 public:
  SemiImplicitEuler(const MechanicsSystem& system, EulerOptions options);
  ~SemiImplicitEuler() override;

  void initialize(double t0, const std::vector<double>& y0) override;
  bool advance_to(double t_out) override;
  void set_event_functions(std::vector<EventFunction> g) override { events_ = std::move(g); }
  double time() const override { return t_; }
  const std::vector<double>& state() const override { return y_; }
  // Backward difference of the last step (and zero for pressures).
  const std::vector<double>& state_derivative() const override { return yp_; }
  SolverStatistics statistics() const override { return stats_; }

  // The step residual and its exact Jacobian (CSR values), exposed for tests.
  void step_residual(const double* u, double* G) const;
  void step_jacobian(const double* u, double* values) const;

 private:
  void step(double dt);
  void attach_linear_solver();
  void check_kin(int code, const char* call, double t) const;
  static int kin_residual(N_Vector u, N_Vector G, void* self);
  static int kin_jacobian(N_Vector u, N_Vector G, SUNMatrix J, void* self, N_Vector, N_Vector);

  const MechanicsSystem& system_;
  EulerOptions options_;
  SundialsContext ctx_;
  std::uint64_t layout_epoch_ = 0;
  std::unique_ptr<VectorHandle> u_, scale_;
  LinearSolverSlot linear_;
  void* kin_ = nullptr;
  std::vector<IncrementalDissipation> dissipation_;  // one per cell, holds step-n geometry
  double t_ = 0, t_next_ = 0;
  std::vector<double> y_, yp_;
  SolverStatistics stats_;
  std::vector<EventFunction> events_;
  std::string callback_error_;    // what a throwing callback said, reported after KINSOL fails
  std::string sundials_message_;  // KINSOL's own last error message (its handler keeps it here)
};

}  // namespace activesurf
