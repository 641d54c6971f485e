#include "integrators/semi_implicit_euler.hpp"

#include <kinsol/kinsol.h>

#include <algorithm>
#include <cmath>
#include <exception>

#include "assembly/flow_solve.hpp"

namespace activesurf {
namespace {

using ConstMap = Eigen::Map<const Eigen::Matrix3Xd>;

void check_kin(int code, const char* call, double t) {
  if (code < 0)
    throw SolverError(std::string(call) + " failed in the Euler step to t = " + std::to_string(t) + ": " +
                      KINGetReturnFlagName(code));
}

}  // namespace

SemiImplicitEuler::SemiImplicitEuler(const MechanicsSystem& system, EulerOptions options)
    : system_(system),
      options_(options),
      u_(system.size(), ctx_),
      scale_(system.size(), ctx_),
      matrix_(make_sparse_matrix(system.pattern(), ctx_)),
      solver_(check_created(SUNLinSol_KLU(u_.v, matrix_.m, ctx_), "SUNLinSol_KLU")) {
  if (!(options.dt > 0)) throw SolverError("Euler time step dt must be positive");
  pattern_version_ = system.pattern_version();
  for (int c = 0; c < system.num_cells(); ++c) {
    const auto& d = system.cell(c).dissipation;
    dissipation_.emplace_back(d.viscosity(), d.friction());
  }
  std::fill(scale_.data(), scale_.data() + system.size(), 1.0);
  kin_ = check_created(KINCreate(ctx_), "KINCreate");
  check_kin(KINInit(kin_, kin_residual, u_.v), "KINInit", 0);
  check_kin(KINSetUserData(kin_, this), "KINSetUserData", 0);
  check_kin(KINSetLinearSolver(kin_, solver_.s, matrix_.m), "KINSetLinearSolver", 0);
  check_kin(KINSetJacFn(kin_, kin_jacobian), "KINSetJacFn", 0);
  check_kin(KINSetMaxSetupCalls(kin_, 1), "KINSetMaxSetupCalls", 0);  // exact Newton
  check_kin(KINSetFuncNormTol(kin_, options.newton_tolerance), "KINSetFuncNormTol", 0);
  check_kin(KINSetScaledStepTol(kin_, 1e-14), "KINSetScaledStepTol", 0);
  check_kin(KINSetNumMaxIters(kin_, options.max_newton_iterations), "KINSetNumMaxIters", 0);
}

SemiImplicitEuler::~SemiImplicitEuler() {
  if (kin_) KINFree(&kin_);
}

// A changed sparsity pattern (adhesion contacts) needs a new matrix and KLU solver.
void SemiImplicitEuler::rebuild_linear_solver_if_needed() {
  if (pattern_version_ == system_.pattern_version()) return;
  pattern_version_ = system_.pattern_version();
  solver_ = LinearSolverHandle();
  matrix_ = MatrixHandle(make_sparse_matrix(system_.pattern(), ctx_));
  solver_ = LinearSolverHandle(check_created(SUNLinSol_KLU(u_.v, matrix_.m, ctx_), "SUNLinSol_KLU"));
  check_kin(KINSetLinearSolver(kin_, solver_.s, matrix_.m), "KINSetLinearSolver", t_);
  check_kin(KINSetJacFn(kin_, kin_jacobian), "KINSetJacFn", t_);
}

void SemiImplicitEuler::initialize(double t0, const std::vector<double>& y0) {
  rebuild_linear_solver_if_needed();
  // Start from the consistent pressures of the configuration (the instantaneous flow).
  const InstantaneousFlow flow = solve_instantaneous_flow(system_, t0, y0, ctx_);
  y_ = flow.y;
  yp_ = flow.ydot;
  t_ = t0;
}

bool SemiImplicitEuler::advance_to(double t_out) {
  while (t_ < t_out - 1e-12 * std::max(1.0, std::abs(t_out))) {
    std::vector<double> before;
    for (const auto& g : events_) before.push_back(g(y_.data()));
    step(std::min(options_.dt, t_out - t_));
    for (std::size_t k = 0; k < events_.size(); ++k)
      if (before[k] > 0 && events_[k](y_.data()) <= 0) return true;  // event within this step
  }
  t_ = std::max(t_, t_out);
  return false;
}

void SemiImplicitEuler::step(double dt) {
  rebuild_linear_solver_if_needed();  // the contact list may have changed the pattern
  t_next_ = t_ + dt;
  for (int c = 0; c < system_.num_cells(); ++c) {
    const auto& m = system_.cell(c);
    dissipation_[c].set_previous_state(*m.table, ConstMap(y_.data() + system_.first_dof(c), 3, m.num_vertices()), dt);
  }
  // Initial guess: the previous state advanced with the previous velocity.
  for (int i = 0; i < system_.size(); ++i) u_.data()[i] = y_[i] + dt * yp_[i];
  const int flag = KINSol(kin_, u_.v, KIN_LINESEARCH, scale_.v, scale_.v);
  check_kin(flag, "KINSol", t_next_);
  // KINSOL's counters restart with every KINSol call: accumulate them per step.
  long iters = 0, fevals = 0, jevals = 0;
  KINGetNumNonlinSolvIters(kin_, &iters);
  KINGetNumFuncEvals(kin_, &fevals);
  KINGetNumJacEvals(kin_, &jevals);
  stats_.steps += 1;
  stats_.nonlinear_iterations += iters;
  stats_.residual_evaluations += fevals;
  stats_.jacobian_evaluations += jevals;
  stats_.linear_setups += jevals;  // exact Newton: one factorisation per Jacobian
  stats_.last_step = dt;
  for (int i = 0; i < system_.size(); ++i) {
    yp_[i] = (u_.data()[i] - y_[i]) / dt;
    y_[i] = u_.data()[i];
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
  } catch (const std::exception&) {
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
    fill_pattern(me->system_.pattern(), J);
    me->step_jacobian(N_VGetArrayPointer(u), SUNSparseMatrix_Data(J));
    return 0;
  } catch (const std::exception&) {
    return -1;
  }
}

}  // namespace activesurf
