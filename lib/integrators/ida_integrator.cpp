#include "integrators/ida_integrator.hpp"

#include <ida/ida.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "assembly/flow_solve.hpp"  // make_sparse_matrix, fill_pattern


namespace activesurf {

std::string SolverStatistics::summary() const {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "steps %ld, residual evaluations %ld, Jacobian evaluations %ld, linear setups "
                "(factorisations) %ld, nonlinear iterations %ld, nonlinear failures %ld, error-test "
                "failures %ld, last step %.3e",
                steps, residual_evaluations, jacobian_evaluations, linear_setups, nonlinear_iterations,
                nonlinear_failures, error_test_failures, last_step);
  return buf;
}

void IdaIntegrator::check(int code, const char* call, double t) const {
  if (code >= 0) return;
  std::string msg = std::string(call) + " failed at t = " + std::to_string(t) + ": " + IDAGetReturnFlagName(code);
  if (!callback_error_.empty()) msg += " (" + callback_error_ + ")";
  throw SolverError(msg);
}

IdaIntegrator::IdaIntegrator(const MechanicsSystem& system, IdaOptions options)
    : system_(system),
      options_(options),
      y_nv_(system.size(), ctx_),
      yp_nv_(system.size(), ctx_),
      id_nv_(system.size(), ctx_),
      matrix_(make_sparse_matrix(system.pattern(), ctx_)),
      solver_(check_created(SUNLinSol_KLU(y_nv_.v, matrix_.m, ctx_), "SUNLinSol_KLU")) {
  pattern_version_ = system.pattern_version();
  const auto id = system.differential_mask();
  std::copy(id.begin(), id.end(), id_nv_.data());
}

IdaIntegrator::~IdaIntegrator() {
  if (mem_) IDAFree(&mem_);
}

int IdaIntegrator::residual(double t, N_Vector y, N_Vector yp, N_Vector r, void* self) {
  auto* me = static_cast<IdaIntegrator*>(self);
  try {
    me->system_.residual(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), N_VGetArrayPointer(r));
  } catch (const std::exception& e) {
    me->callback_error_ = e.what();
    return -1;  // unrecoverable: IDA stops and reports the residual failure
  }
  // A trial state with a degenerate surface gives non-finite values: let IDA cut the step.
  const double* f = N_VGetArrayPointer(r);
  for (int i = 0; i < me->system_.size(); ++i)
    if (!std::isfinite(f[i])) return 1;
  return 0;
}

int IdaIntegrator::roots(double, N_Vector y, N_Vector, double* g, void* self) {
  auto* me = static_cast<IdaIntegrator*>(self);
  for (std::size_t k = 0; k < me->events_.size(); ++k) g[k] = me->events_[k](N_VGetArrayPointer(y));
  return 0;
}

int IdaIntegrator::jacobian(double t, double cj, N_Vector y, N_Vector yp, N_Vector, SUNMatrix J, void* self,
                            N_Vector, N_Vector, N_Vector) {
  auto* me = static_cast<IdaIntegrator*>(self);
  try {
    fill_pattern(me->system_.pattern(), J);  // IDA zeroes the index arrays before each call
    me->system_.matrix(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), 1.0, cj, SUNSparseMatrix_Data(J));
    return 0;
  } catch (const std::exception& e) {
    me->callback_error_ = e.what();
    return -1;
  }
}

// Adhesion contacts can change the sparsity pattern between two runs of the integrator: a
// new pattern needs a new matrix and a new KLU solver (and KLU's symbolic analysis).
void IdaIntegrator::rebuild_linear_solver_if_needed() {
  if (pattern_version_ == system_.pattern_version()) return;
  pattern_version_ = system_.pattern_version();
  solver_ = LinearSolverHandle();
  matrix_ = MatrixHandle(make_sparse_matrix(system_.pattern(), ctx_));
  solver_ = LinearSolverHandle(check_created(SUNLinSol_KLU(y_nv_.v, matrix_.m, ctx_), "SUNLinSol_KLU"));
  if (mem_) {
    // A new linear solver restarts the linear-solver counters only (not IDA's history).
    long nje = 0, nre = 0;
    IDAGetNumJacEvals(mem_, &nje);
    IDAGetNumLinResEvals(mem_, &nre);
    before_reinit_.jacobian_evaluations += nje;
    before_reinit_.residual_evaluations += nre;
    check(IDASetLinearSolver(mem_, solver_.s, matrix_.m), "IDASetLinearSolver", t_);
    check(IDASetJacFn(mem_, jacobian), "IDASetJacFn", t_);
  }
}

void IdaIntegrator::initialize(double t0, const std::vector<double>& y0) {
  // IDAReInit restarts IDA's counters: keep the totals so far (after a linear-solver
  // rebuild, which banks the linear-solver counters itself).
  rebuild_linear_solver_if_needed();
  if (mem_) before_reinit_ = statistics();
  // IDACalcIC below finds ydot and the pressures; at fixed positions F is linear in them,
  // so any guess converges at once: take the last velocities when the size still matches
  // (a restart after an event), else rest. (A separate instantaneous-flow solve as the
  // guess would cost one more factorisation per start.)
  std::copy(y0.begin(), y0.end(), y_nv_.data());
  if (static_cast<int>(yp_.size()) == system_.size()) std::copy(yp_.begin(), yp_.end(), yp_nv_.data());
  else std::fill(yp_nv_.data(), yp_nv_.data() + system_.size(), 0.0);
  if (!mem_) {
    mem_ = check_created(IDACreate(ctx_), "IDACreate");
    check(IDAInit(mem_, residual, t0, y_nv_.v, yp_nv_.v), "IDAInit", t0);
    check(IDASetUserData(mem_, this), "IDASetUserData", t0);
    check(IDASStolerances(mem_, options_.relative_tolerance, options_.absolute_tolerance), "IDASStolerances", t0);
    check(IDASetId(mem_, id_nv_.v), "IDASetId", t0);
    check(IDASetLinearSolver(mem_, solver_.s, matrix_.m), "IDASetLinearSolver", t0);
    check(IDASetJacFn(mem_, jacobian), "IDASetJacFn", t0);
    check(IDASetMaxOrd(mem_, options_.max_order), "IDASetMaxOrd", t0);
    check(IDASetMaxNumSteps(mem_, options_.max_steps), "IDASetMaxNumSteps", t0);
    if (options_.max_step > 0) check(IDASetMaxStep(mem_, options_.max_step), "IDASetMaxStep", t0);
    if (options_.min_step > 0) check(IDASetMinStep(mem_, options_.min_step), "IDASetMinStep", t0);
    // Pressures are Lagrange multipliers: exclude them from the local error test.
    check(IDASetSuppressAlg(mem_, SUNTRUE), "IDASetSuppressAlg", t0);
    if (!events_.empty()) {
      check(IDARootInit(mem_, static_cast<int>(events_.size()), roots), "IDARootInit", t0);
      std::vector<int> falling(events_.size(), -1);  // positive -> negative only
      check(IDASetRootDirection(mem_, falling.data()), "IDASetRootDirection", t0);
    }
  } else {
    check(IDAReInit(mem_, t0, y_nv_.v, yp_nv_.v), "IDAReInit", t0);
  }
  // IDA's own consistent-initial-condition step (DESIGN.md §2): algebraic y and all of ydot.
  const double first_out = t0 + std::max(1e-6, 1e-3 * std::abs(t0));
  check(IDACalcIC(mem_, IDA_YA_YDP_INIT, first_out), "IDACalcIC", t0);
  check(IDAGetConsistentIC(mem_, y_nv_.v, yp_nv_.v), "IDAGetConsistentIC", t0);
  t_ = t0;
  pull();
}

bool IdaIntegrator::advance_to(double t_out) {
  if (!mem_) throw SolverError("IdaIntegrator::advance_to called before initialize");
  if (!(t_out > t_)) return false;
  // A changed contact list: new matrix and KLU analysis, IDA's step history kept.
  rebuild_linear_solver_if_needed();
  check(IDASetStopTime(mem_, t_out), "IDASetStopTime", t_);
  double t_reached = t_;
  while (t_reached < t_out) {
    const int flag = IDASolve(mem_, t_out, &t_reached, y_nv_.v, yp_nv_.v, IDA_NORMAL);
    check(flag, "IDASolve", t_reached);
    if (flag == IDA_ROOT_RETURN) {
      t_ = t_reached;
      pull();
      return true;
    }
    if (flag == IDA_TSTOP_RETURN) break;
  }
  t_ = t_out;
  pull();
  return false;
}

void IdaIntegrator::pull() {
  y_.assign(y_nv_.data(), y_nv_.data() + system_.size());
  yp_.assign(yp_nv_.data(), yp_nv_.data() + system_.size());
}

SolverStatistics IdaIntegrator::statistics() const {
  SolverStatistics s;
  if (!mem_) return s;
  long lin_res = 0;
  IDAGetNumSteps(mem_, &s.steps);
  IDAGetNumResEvals(mem_, &s.residual_evaluations);
  IDAGetNumLinResEvals(mem_, &lin_res);
  s.residual_evaluations += lin_res;
  IDAGetNumJacEvals(mem_, &s.jacobian_evaluations);
  IDAGetNumLinSolvSetups(mem_, &s.linear_setups);
  IDAGetNumNonlinSolvIters(mem_, &s.nonlinear_iterations);
  IDAGetNumNonlinSolvConvFails(mem_, &s.nonlinear_failures);
  IDAGetNumErrTestFails(mem_, &s.error_test_failures);
  IDAGetLastStep(mem_, &s.last_step);
  s.steps += before_reinit_.steps;
  s.residual_evaluations += before_reinit_.residual_evaluations;
  s.jacobian_evaluations += before_reinit_.jacobian_evaluations;
  s.linear_setups += before_reinit_.linear_setups;
  s.nonlinear_iterations += before_reinit_.nonlinear_iterations;
  s.nonlinear_failures += before_reinit_.nonlinear_failures;
  s.error_test_failures += before_reinit_.error_test_failures;
  return s;
}

}  // namespace activesurf
