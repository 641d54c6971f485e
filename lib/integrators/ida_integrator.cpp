#include "integrators/ida_integrator.hpp"

#include <ida/ida.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <new>

#include "assembly/flow_solve.hpp"  // solve_instantaneous_flow
#include "integrators/sundials_messages.hpp"

namespace activesurf {

std::string SolverStatistics::summary() const {
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "steps %ld, residual evaluations %ld, Jacobian evaluations %ld, linear setups "
                "(factorisations) %ld, nonlinear iterations %ld, nonlinear failures %ld, error-test "
                "failures %ld, linear iterations %ld, last step %.3e",
                steps, residual_evaluations, jacobian_evaluations, linear_setups, nonlinear_iterations,
                nonlinear_failures, error_test_failures, linear_iterations, last_step);
  return buf;
}

SolverStatistics& SolverStatistics::operator+=(const SolverStatistics& o) {
  steps += o.steps;
  residual_evaluations += o.residual_evaluations;
  jacobian_evaluations += o.jacobian_evaluations;
  linear_setups += o.linear_setups;
  nonlinear_iterations += o.nonlinear_iterations;
  nonlinear_failures += o.nonlinear_failures;
  error_test_failures += o.error_test_failures;
  linear_iterations += o.linear_iterations;
  return *this;
}

void apply_ida_options(void* mem, const IdaOptions& o) {
  check_sundials(IDASetMaxOrd(mem, o.max_order), "IDASetMaxOrd");
  check_sundials(IDASetMaxNumSteps(mem, o.max_steps), "IDASetMaxNumSteps");
  check_sundials(IDASetDeltaCjLSetup(mem, o.delta_cj_lsetup), "IDASetDeltaCjLSetup");
  if (o.max_step > 0) check_sundials(IDASetMaxStep(mem, o.max_step), "IDASetMaxStep");
  if (o.min_step > 0) check_sundials(IDASetMinStep(mem, o.min_step), "IDASetMinStep");
  if (o.suppress_algebraic) check_sundials(IDASetSuppressAlg(mem, SUNTRUE), "IDASetSuppressAlg");
}

SolverStatistics read_ida_counters(void* mem) {
  SolverStatistics s;
  long lin_res = 0;
  check_sundials(IDAGetNumSteps(mem, &s.steps), "IDAGetNumSteps");
  check_sundials(IDAGetNumResEvals(mem, &s.residual_evaluations), "IDAGetNumResEvals");
  check_sundials(IDAGetNumLinResEvals(mem, &lin_res), "IDAGetNumLinResEvals");
  s.residual_evaluations += lin_res;
  check_sundials(IDAGetNumJacEvals(mem, &s.jacobian_evaluations), "IDAGetNumJacEvals");
  check_sundials(IDAGetNumLinSolvSetups(mem, &s.linear_setups), "IDAGetNumLinSolvSetups");
  check_sundials(IDAGetNumNonlinSolvIters(mem, &s.nonlinear_iterations), "IDAGetNumNonlinSolvIters");
  check_sundials(IDAGetNumNonlinSolvConvFails(mem, &s.nonlinear_failures), "IDAGetNumNonlinSolvConvFails");
  check_sundials(IDAGetNumErrTestFails(mem, &s.error_test_failures), "IDAGetNumErrTestFails");
  check_sundials(IDAGetNumLinIters(mem, &s.linear_iterations), "IDAGetNumLinIters");
  check_sundials(IDAGetLastStep(mem, &s.last_step), "IDAGetLastStep");
  return s;
}

void set_falling_roots(void* mem, int count, IDARootFn g, double t, const IdaCheck& check) {
  check(IDARootInit(mem, count, count == 0 ? nullptr : g), "IDARootInit", t);
  if (count == 0) return;
  std::vector<int> falling(static_cast<std::size_t>(count), -1);
  check(IDASetRootDirection(mem, falling.data()), "IDASetRootDirection", t);
}

void calc_consistent_start(void* mem, double t0, N_Vector y, N_Vector yp, const IdaCheck& check) {
  const double first_out = t0 + std::max(1e-6, 1e-3 * std::abs(t0));
  check(IDACalcIC(mem, IDA_YA_YDP_INIT, first_out), "IDACalcIC", t0);
  check(IDAGetConsistentIC(mem, y, yp), "IDAGetConsistentIC", t0);
}

bool solve_until(void* mem, double t_out, N_Vector y, N_Vector yp, double& t_reached, const IdaCheck& check) {
  while (t_reached < t_out) {
    // IDA_NORMAL: IDA steps to or past t_out and returns the solution there (interpolated
    // when it stepped past), or the earlier root of an event function.
    const int flag = IDASolve(mem, t_out, &t_reached, y, yp, IDA_NORMAL);
    check(flag, "IDASolve", t_reached);
    if (flag == IDA_ROOT_RETURN) return true;
    if (flag == IDA_TSTOP_RETURN || flag == IDA_SUCCESS) break;
  }
  return false;
}

void IdaIntegrator::check(int code, const char* call, double t) const {
  if (code >= 0) return;
  throw SolverError(solver_failure(std::string(call) + " failed at t = " + std::to_string(t),
                                   take_flag_name(IDAGetReturnFlagName(code)), callback_error_, sundials_message_));
}

IdaIntegrator::IdaIntegrator(const MechanicsSystem& system, IdaOptions options)
    : system_(system), options_(options), linear_(options.linear_solver, ctx_) {}

IdaIntegrator::~IdaIntegrator() {
  if (mem_) IDAFree(&mem_);
}

void IdaIntegrator::free_memory() {
  if (!mem_) return;
  banked_ += current_counters();
  IDAFree(&mem_);
  mem_ = nullptr;
}

void IdaIntegrator::set_event_functions(std::vector<EventFunction> g) {
  events_ = std::move(g);
  events_changed_ = true;
}

int IdaIntegrator::residual(double t, N_Vector y, N_Vector yp, N_Vector r, void* self) {
  auto* me = static_cast<IdaIntegrator*>(self);
  try {
    me->system_.residual(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), N_VGetArrayPointer(r));
  } catch (const std::exception& e) {
    me->callback_error_ = callback_error_text(e);
    return -1;  // unrecoverable: IDA stops and reports the residual failure
  }
  // A trial state with a degenerate surface gives non-finite values: let IDA cut the step.
  const double* f = N_VGetArrayPointer(r);
  for (sunindextype i = 0; i < N_VGetLength(r); ++i)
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
    me->linear_.prepare_jacobian(me->system_, J);  // the current contacts' structure
    me->system_.matrix(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), 1.0, cj, SUNSparseMatrix_Data(J));
    return 0;
  } catch (const std::exception& e) {
    me->callback_error_ = callback_error_text(e);
    return -1;
  }
}

void IdaIntegrator::create_memory(double t0) {
  mem_ = check_created(IDACreate(ctx_), "IDACreate");
  check(IDASetErrHandlerFn(mem_, keep_sundials_message, &sundials_message_), "IDASetErrHandlerFn", t0);
  check(IDAInit(mem_, residual, t0, y_nv_->v, yp_nv_->v), "IDAInit", t0);
  check(IDASetUserData(mem_, this), "IDASetUserData", t0);
  check(IDASStolerances(mem_, options_.relative_tolerance, options_.absolute_tolerance), "IDASStolerances", t0);
  check(IDASetId(mem_, id_nv_->v), "IDASetId", t0);
  check(IDASetLinearSolver(mem_, linear_.solver(), linear_.matrix()), "IDASetLinearSolver", t0);
  check(IDASetJacFn(mem_, jacobian), "IDASetJacFn", t0);
  apply_ida_options(mem_, options_);
  events_changed_ = true;
}

void IdaIntegrator::initialize(double t0, const std::vector<double>& y0) {
  check_state_size(system_.layout(), y0.size(), "IdaIntegrator::initialize: the initial state");
  const int n = system_.size();
  const bool new_layout = !y_nv_ || layout_epoch_ != system_.layout_epoch();
  if (new_layout) {
    // Other cells: everything sized by the layout is made again (docs/design.md §4).
    free_memory();
    layout_epoch_ = system_.layout_epoch();
    y_nv_ = std::make_unique<VectorHandle>(n, ctx_);
    yp_nv_ = std::make_unique<VectorHandle>(n, ctx_);
    id_nv_ = std::make_unique<VectorHandle>(n, ctx_);
    const auto id = system_.differential_mask();
    std::copy(id.begin(), id.end(), id_nv_->data());
  }
  linear_.update(system_, y_nv_->v);  // new only with new cells (then IDA's memory is new too)
  // The consistent ydot and pressures, solved exactly: F is linear in them at fixed positions.
  // IDACalcIC alone is not enough: it returns without applying its first Newton step when
  // that step is small in IDA's weighted norm (a state near rest, as after a restart), and
  // would keep the guess. Given the solution it confirms it in one residual evaluation.
  const InstantaneousFlow flow = solve_instantaneous_flow(system_, t0, y0, ctx_, options_.linear_solver);
  std::copy(flow.y.begin(), flow.y.end(), y_nv_->data());
  std::copy(flow.ydot.begin(), flow.ydot.end(), yp_nv_->data());
  if (!mem_) {
    create_memory(t0);
  } else {
    banked_ += current_counters();  // IDAReInit restarts IDA's counters
    check(IDAReInit(mem_, t0, y_nv_->v, yp_nv_->v), "IDAReInit", t0);
  }
  const IdaCheck checked = [this](int code, const char* call, double t) { check(code, call, t); };
  if (events_changed_) {
    set_falling_roots(mem_, static_cast<int>(events_.size()), roots, t0, checked);
    events_changed_ = false;
  }
  // IDA's own consistent-initial-condition step (docs/design.md §2).
  calc_consistent_start(mem_, t0, y_nv_->v, yp_nv_->v, checked);
  t_ = t0;
  pull();
}

bool IdaIntegrator::advance_to(double t_out) {
  if (!mem_) throw SolverError("IdaIntegrator::advance_to called before initialize");
  if (layout_epoch_ != system_.layout_epoch())
    throw SolverError("IdaIntegrator::advance_to: the system's cells changed since initialize; initialize with the new state");
  if (!(t_out > t_)) return false;
  // A changed contact list keeps the matrix and its factorisation until IDA's next Jacobian
  // (LinearSolverSlot::prepare_jacobian).
  if (options_.stop_at_outputs) check(IDASetStopTime(mem_, t_out), "IDASetStopTime", t_);
  double t_reached = t_;
  const bool root = solve_until(mem_, t_out, y_nv_->v, yp_nv_->v, t_reached,
                                [this](int code, const char* call, double t) { check(code, call, t); });
  t_ = root ? t_reached : t_out;
  pull();
  return root;
}

void IdaIntegrator::pull() {
  const int n = system_.size();
  y_.assign(y_nv_->data(), y_nv_->data() + n);
  yp_.assign(yp_nv_->data(), yp_nv_->data() + n);
}

SolverStatistics IdaIntegrator::current_counters() const { return mem_ ? read_ida_counters(mem_) : SolverStatistics{}; }

SolverStatistics IdaIntegrator::statistics() const {
  SolverStatistics s = current_counters();
  const double last = s.last_step;
  s += banked_;
  s.last_step = last;
  return s;
}

}  // namespace activesurf
