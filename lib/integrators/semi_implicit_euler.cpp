#include "integrators/semi_implicit_euler.hpp"

#include <kinsol/kinsol.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <new>

#include "assembly/flow_solve.hpp"
#include "integrators/sundials_messages.hpp"

namespace activesurf {
namespace {

using ConstMap = Eigen::Map<const Eigen::Matrix3Xd>;

}  // namespace

void apply_euler_newton_options(void* kin, const EulerOptions& options) {
  auto set = [](int code, const char* call) {
    if (code < 0) throw SolverError(std::string(call) + " failed: " + take_flag_name(KINGetReturnFlagName(code)));
  };
  set(KINSetMaxSetupCalls(kin, 1), "KINSetMaxSetupCalls");
  set(KINSetFuncNormTol(kin, options.newton_tolerance), "KINSetFuncNormTol");
  set(KINSetScaledStepTol(kin, 1e-14), "KINSetScaledStepTol");
  set(KINSetNumMaxIters(kin, options.max_newton_iterations), "KINSetNumMaxIters");
}

bool advance_in_fixed_steps(double& t, double t_out, double dt, const std::vector<Integrator::EventFunction>& events,
                            const std::vector<double>& y, const std::function<void(double)>& step,
                            std::vector<int>* found) {
  if (found) found->assign(events.size(), 0);
  std::vector<double> before(events.size());
  while (t < t_out - 1e-12 * std::max(1.0, std::abs(t_out))) {
    for (std::size_t k = 0; k < events.size(); ++k) before[k] = events[k](y.data());
    step(std::min(dt, t_out - t));
    bool fired = false;
    for (std::size_t k = 0; k < events.size(); ++k)
      if (before[k] > 0 && events[k](y.data()) <= 0) {
        fired = true;
        if (found) (*found)[k] = -1;
      }
    if (fired) return true;
  }
  t = std::max(t, t_out);
  return false;
}

void add_euler_step_counters(void* kin, long setups, double dt, SolverStatistics& s) {
  long iters = 0, fevals = 0, lin_iters = 0;
  auto get = [](int code, const char* call) {
    if (code < 0) throw SolverError(std::string(call) + " failed: " + take_flag_name(KINGetReturnFlagName(code)));
  };
  get(KINGetNumNonlinSolvIters(kin, &iters), "KINGetNumNonlinSolvIters");
  get(KINGetNumFuncEvals(kin, &fevals), "KINGetNumFuncEvals");
  get(KINGetNumLinIters(kin, &lin_iters), "KINGetNumLinIters");
  s.steps += 1;
  s.nonlinear_iterations += iters;
  s.residual_evaluations += fevals;
  s.jacobian_evaluations += setups;
  s.linear_setups += setups;  // exact Newton: one factorisation per Jacobian
  s.linear_iterations += lin_iters;
  s.last_step = dt;
}

void SemiImplicitEuler::check_kin(int code, const char* call, double t) const {
  if (code >= 0) return;
  throw SolverError(solver_failure(std::string(call) + " failed in the Euler step to t = " + std::to_string(t),
                                   take_flag_name(KINGetReturnFlagName(code)), callback_error_, sundials_message_));
}

SemiImplicitEuler::SemiImplicitEuler(const MechanicsSystem& system, EulerOptions options)
    : system_(system), options_(options), linear_(options.linear_solver, ctx_) {
  if (!(options.dt > 0)) throw SolverError("Euler time step dt must be positive");
}

SemiImplicitEuler::~SemiImplicitEuler() {
  if (kin_) KINFree(&kin_);
}

void SemiImplicitEuler::attach_linear_solver() {
  check_kin(KINSetLinearSolver(kin_, linear_.solver(), linear_.matrix()), "KINSetLinearSolver", t_);
  check_kin(KINSetJacFn(kin_, kin_jacobian), "KINSetJacFn", t_);
}

void SemiImplicitEuler::initialize(double t0, const std::vector<double>& y0) {
  check_state_size(system_.layout(), y0.size(), "SemiImplicitEuler::initialize: the initial state");
  const int n = system_.size();
  if (!u_ || layout_epoch_ != system_.layout_epoch()) {
    // Other cells: vectors, KINSOL memory and the per-cell step data are made again.
    if (kin_) KINFree(&kin_);
    layout_epoch_ = system_.layout_epoch();
    u_ = std::make_unique<VectorHandle>(n, ctx_);
    scale_ = std::make_unique<VectorHandle>(n, ctx_);
    std::fill(scale_->data(), scale_->data() + n, 1.0);
    dissipation_.clear();
    for (int c = 0; c < system_.num_cells(); ++c) {
      const auto& d = system_.cell(c).dissipation;
      dissipation_.emplace_back(d.viscosity(), d.friction());
    }
    linear_.update(system_, u_->v);
    kin_ = check_created(KINCreate(ctx_), "KINCreate");
    check_kin(KINSetErrHandlerFn(kin_, keep_sundials_message, &sundials_message_), "KINSetErrHandlerFn", t0);
    check_kin(KINInit(kin_, kin_residual, u_->v), "KINInit", t0);
    check_kin(KINSetUserData(kin_, this), "KINSetUserData", t0);
    attach_linear_solver();
    apply_euler_newton_options(kin_, options_);
  }
  // Start from the consistent pressures of the configuration (the instantaneous flow).
  const InstantaneousFlow flow = solve_instantaneous_flow(system_, t0, y0, ctx_, options_.linear_solver);
  y_ = flow.y;
  yp_ = flow.ydot;
  t_ = t0;
}

bool SemiImplicitEuler::advance_to(double t_out) {
  return advance_in_fixed_steps(t_, t_out, options_.dt, events_, y_, [this](double h) { step(h); });
}

void SemiImplicitEuler::step(double dt) {
  if (layout_epoch_ != system_.layout_epoch())
    throw SolverError("SemiImplicitEuler: the system's cells changed since initialize; initialize with the new state");
  t_next_ = t_ + dt;
  for (int c = 0; c < system_.num_cells(); ++c) {
    const auto& m = system_.cell(c);
    dissipation_[c].set_previous_state(*m.table, ConstMap(y_.data() + system_.first_dof(c), 3, m.num_vertices()), dt);
  }
  // Initial guess: the previous state advanced with the previous velocity.
  for (int i = 0; i < system_.size(); ++i) u_->data()[i] = y_[i] + dt * yp_[i];
  const int flag = KINSol(kin_, u_->v, KIN_LINESEARCH, scale_->v, scale_->v);
  check_kin(flag, "KINSol", t_next_);
  long jevals = 0;
  check_kin(KINGetNumJacEvals(kin_, &jevals), "KINGetNumJacEvals", t_next_);
  add_euler_step_counters(kin_, jevals, dt, stats_);
  for (int i = 0; i < system_.size(); ++i) {
    yp_[i] = (u_->data()[i] - y_[i]) / dt;
    y_[i] = u_->data()[i];
  }
  for (int c = 0; c < system_.num_cells(); ++c)
    if (system_.pressure_dof(c) >= 0) yp_[system_.pressure_dof(c)] = 0.0;
  t_ = t_next_;
}

// G_X = d(Phi + E + W_adhesion)/dX - P grad V,  G_P = V(X) - V0(t^{n+1}): the system's step
// form, with the same energy and pair terms as the IDA residual.
void SemiImplicitEuler::step_residual(const double* u, double* G) const {
  system_.step_residual(t_next_, u, dissipation_, G);
}

void SemiImplicitEuler::step_jacobian(const double* u, double* values) const {
  system_.step_matrix(t_next_, u, dissipation_, values);
}

int SemiImplicitEuler::kin_residual(N_Vector u, N_Vector G, void* self) {
  auto* me = static_cast<SemiImplicitEuler*>(self);
  try {
    me->step_residual(N_VGetArrayPointer(u), N_VGetArrayPointer(G));
  } catch (const std::exception& e) {
    me->callback_error_ = callback_error_text(e);
    return -1;
  }
  const double* g = N_VGetArrayPointer(G);
  for (int i = 0; i < me->system_.size(); ++i)
    if (!std::isfinite(g[i])) return 1;  // recoverable: KINSOL's line search backs off
  return 0;
}

int SemiImplicitEuler::kin_jacobian(N_Vector u, N_Vector, SUNMatrix J, void* self, N_Vector, N_Vector) {
  auto* me = static_cast<SemiImplicitEuler*>(self);
  try {
    me->linear_.prepare_jacobian(me->system_, J);  // the current contacts' structure
    me->step_jacobian(N_VGetArrayPointer(u), SUNSparseMatrix_Data(J));
    return 0;
  } catch (const std::exception& e) {
    me->callback_error_ = callback_error_text(e);
    return -1;
  }
}

}  // namespace activesurf
