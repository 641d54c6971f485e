#pragma once
#include <memory>
#include <string>

#include "assembly/mechanics_system.hpp"
#include "assembly/sundials_support.hpp"
#include "integrators/integrator.hpp"

namespace activesurf {

struct IdaOptions {
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-8;
  int max_order = 5;
  double max_step = 0;   // 0: no limit
  double min_step = 0;
  long max_steps = 100000;  // between two output times
};

// SUNDIALS IDA (variable-order, variable-step BDF) on the index-1 DAE of MechanicsSystem:
// differential positions, algebraic pressures (IDASetId), the exact sparse Jacobian
// alpha = 1, beta = c_j in a CSR SUNMatrix solved by SUNLinSol_KLU. IDA's modified Newton
// reuses that Jacobian across steps until convergence degrades. Every SUNDIALS return
// code is checked; failures throw SolverError naming the call and the time.
class IdaIntegrator : public Integrator {
 public:
  IdaIntegrator(const MechanicsSystem& system, IdaOptions options);
  ~IdaIntegrator() override;

  void initialize(double t0, const std::vector<double>& y0) override;
  bool advance_to(double t_out) override;
  void set_event_functions(std::vector<EventFunction> g) override { events_ = std::move(g); }
  double time() const override { return t_; }
  const std::vector<double>& state() const override { return y_; }
  const std::vector<double>& state_derivative() const override { return yp_; }
  SolverStatistics statistics() const override;

 private:
  static int residual(double t, N_Vector y, N_Vector yp, N_Vector r, void* self);
  static int roots(double t, N_Vector y, N_Vector yp, double* g, void* self);
  static int jacobian(double t, double cj, N_Vector y, N_Vector yp, N_Vector r, SUNMatrix J, void* self,
                      N_Vector, N_Vector, N_Vector);
  void pull();
  void check(int code, const char* call, double t) const;

  std::string callback_error_;
  SolverStatistics before_reinit_;
  std::vector<EventFunction> events_;  // IDAReInit restarts IDA's counters: keep the earlier ones  // what a throwing callback said, reported after IDA fails
  const MechanicsSystem& system_;
  IdaOptions options_;
  SundialsContext ctx_;
  int pattern_version_ = -1;  // of the system pattern the matrix and solver were built for
  void rebuild_linear_solver_if_needed();
  VectorHandle y_nv_, yp_nv_, id_nv_;
  MatrixHandle matrix_;
  LinearSolverHandle solver_;
  void* mem_ = nullptr;
  double t_ = 0;
  std::vector<double> y_, yp_;
};

}  // namespace activesurf
