#pragma once
#include <ida/ida.h>

#include <functional>
#include <memory>
#include <string>

#include "assembly/linear_solvers.hpp"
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
  LinearSolverOptions linear_solver{};
  // IDASetDeltaCjLSetup: IDA re-forms the Jacobian when c_j has changed by more than this
  // relative amount since the last one. SUNDIALS' default is 0.25; 0.5 needs 30-70 % fewer
  // Jacobians for errors within a factor 2 (doublet and spheroid, docs/performance.md).
  double delta_cj_lsetup = 0.5;
  // Exclude the algebraic unknowns (pressures) from the local error test (IDASetSuppressAlg).
  // SUNDIALS discourages it for index-1 systems, and measured it buys nothing here (~10 %
  // fewer steps, pressures then not error-controlled): off.
  bool suppress_algebraic = false;
  // advance_to lands IDA exactly on each output time (IDASetStopTime), or lets it step past
  // and returns the state interpolated there (no step is shortened for an output).
  bool stop_at_outputs = true;
};

// IDA's settings that come from the options alone (order and step limits, c_j re-setup,
// algebraic suppression), for every IDA we create; throws SolverError naming the call.
void apply_ida_options(void* ida_mem, const IdaOptions& options);
// IDA's counters (residual evaluations including the linear solver's; jacobian_evaluations
// from IDAGetNumJacEvals: zero for matrix-free solvers).
SolverStatistics read_ida_counters(void* ida_mem);

// The control flow both IDA integrators (this serial one, the distributed one) share; each
// passes its own check, which throws SolverError naming the call and the time.
using IdaCheck = std::function<void(int code, const char* call, double t)>;
// `count` event functions evaluated by `g`, each firing from positive to negative only.
void set_falling_roots(void* ida_mem, int count, IDARootFn g, double t, const IdaCheck& check);
// IDA's consistent-initial-condition step at t0 (algebraic y and all of ydot), left in y, yp.
void calc_consistent_start(void* ida_mem, double t0, N_Vector y, N_Vector yp, const IdaCheck& check);
// IDASolve (IDA_NORMAL) towards t_out: true at the earlier root of an event function, false
// at t_out; t_reached is where IDA stopped.
bool solve_until(void* ida_mem, double t_out, N_Vector y, N_Vector yp, double& t_reached, const IdaCheck& check);

// SUNDIALS IDA (variable-order, variable-step BDF) on the index-1 DAE of MechanicsSystem:
// differential positions, algebraic pressures (IDASetId), the exact sparse Jacobian
// alpha = 1, beta = c_j in a CSR SUNMatrix solved by the linear solver of the options
// (linear_solvers.hpp). IDA's modified Newton reuses that Jacobian across steps until
// convergence degrades. When the system's cells change (a new layout epoch), initialize()
// rebuilds vectors, matrix, linear solver and IDA's memory from scratch; when only the
// contacts change the pattern, IDA keeps its history and the factorisation of the old pattern
// until its own next Jacobian evaluation, which is made on the new pattern (LinearSolverSlot).
// Every SUNDIALS return code is checked; failures throw SolverError naming the call and the
// time.
class IdaIntegrator : public Integrator {
 public:
  IdaIntegrator(const MechanicsSystem& system, IdaOptions options);
  ~IdaIntegrator() override;

  void initialize(double t0, const std::vector<double>& y0) override;
  bool advance_to(double t_out) override;
  void set_event_functions(std::vector<EventFunction> g) override;
  double time() const override { return t_; }
  const std::vector<double>& state() const override { return y_; }
  const std::vector<double>& state_derivative() const override { return yp_; }
  SolverStatistics statistics() const override;

 private:
  static int residual(double t, N_Vector y, N_Vector yp, N_Vector r, void* self);
  static int roots(double t, N_Vector y, N_Vector yp, double* g, void* self);
  static int jacobian(double t, double cj, N_Vector y, N_Vector yp, N_Vector r, SUNMatrix J, void* self,
                      N_Vector, N_Vector, N_Vector);
  void create_memory(double t0);
  void free_memory();
  void pull();
  void check(int code, const char* call, double t) const;
  SolverStatistics current_counters() const;

  const MechanicsSystem& system_;
  IdaOptions options_;
  SundialsContext ctx_;
  std::uint64_t layout_epoch_ = 0;  // of the layout the vectors and IDA memory were made for
  std::unique_ptr<VectorHandle> y_nv_, yp_nv_, id_nv_;
  LinearSolverSlot linear_;
  void* mem_ = nullptr;
  bool events_changed_ = false;
  std::vector<EventFunction> events_;
  // IDA's counters restart with IDAReInit, new memory or a new linear solver: the totals of
  // the earlier runs are kept here.
  SolverStatistics banked_;
  std::string callback_error_;  // what a throwing callback said, reported after IDA fails
  std::string sundials_message_;  // IDA's own last error message (its handler keeps it here)
  double t_ = 0;
  std::vector<double> y_, yp_;
};

}  // namespace activesurf
