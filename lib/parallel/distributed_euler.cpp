#include "parallel/distributed_euler.hpp"

#include <kinsol/kinsol.h>
#include <sunlinsol/sunlinsol_spgmr.h>

#include <algorithm>
#include <cmath>
#include <exception>

#include "integrators/sundials_messages.hpp"
#include "parallel/distributed_support.hpp"

namespace activesurf {

DistributedEuler::DistributedEuler(DistributedSystem& system, EulerOptions options)
    : system_(system),
      options_(options),
      comm_(system.comm()),
      blocks_(options.linear_solver.distributed_blocks, options.linear_solver.petsc_options) {
  if (!(options.dt > 0)) throw SolverError("Euler time step dt must be positive");
  check_sundials(SUNContext_Create(&comm_, &ctx_), "SUNContext_Create");
}

DistributedEuler::~DistributedEuler() {
  free_memory();
  if (ctx_) SUNContext_Free(&ctx_);
}

void DistributedEuler::free_memory() {
  if (kin_) KINFree(&kin_);
  if (gmres_) SUNLinSolFree(gmres_);
  for (N_Vector* v : {&u_, &scale_})
    if (*v) {
      N_VDestroy(*v);
      *v = nullptr;
    }
  kin_ = nullptr;
  gmres_ = nullptr;
}

void DistributedEuler::check(int code, const char* call, double t) const {
  if (code >= 0) return;
  throw SolverError(solver_failure(std::string(call) + " failed in the Euler step to t = " + std::to_string(t),
                                   take_flag_name(KINGetReturnFlagName(code)), callback_error_, sundials_message_));
}

void DistributedEuler::initialize(double t0, const std::vector<double>& y0) {
  if (static_cast<int>(y0.size()) != system_.owned_size())
    throw SolverError("DistributedEuler::initialize: the owned state has " + std::to_string(y0.size()) +
                      " entries, this rank's cells " + std::to_string(system_.owned_size()));
  free_memory();  // a new start: the owned cells may have changed
  dissipation_.clear();
  for (int k = 0; k < static_cast<int>(system_.owned_cells().size()); ++k) {
    const auto& d = system_.local().cell(k).dissipation;
    dissipation_.emplace_back(d.viscosity(), d.friction());
  }
  u_ = new_owned_vector(system_, ctx_);
  scale_ = check_created(N_VClone(u_), "N_VClone");
  N_VConst(1.0, scale_);
  kin_ = check_created(KINCreate(ctx_), "KINCreate");
  check(KINSetErrHandlerFn(kin_, keep_sundials_message, &sundials_message_), "KINSetErrHandlerFn", t0);
  check(KINInit(kin_, residual, u_), "KINInit", t0);
  check(KINSetUserData(kin_, this), "KINSetUserData", t0);
  gmres_ = check_created(SUNLinSol_SPGMR(u_, SUN_PREC_RIGHT, options_.linear_solver.krylov_dimension, ctx_),
                         "SUNLinSol_SPGMR");
  check_sundials(SUNLinSol_SPGMRSetMaxRestarts(gmres_, options_.linear_solver.krylov_restarts),
                 "SUNLinSol_SPGMRSetMaxRestarts");
  check(KINSetLinearSolver(kin_, gmres_, nullptr), "KINSetLinearSolver", t0);
  check(KINSetPreconditioner(kin_, preconditioner_setup, preconditioner_solve), "KINSetPreconditioner", t0);
  check(KINSetJacTimesVecFn(kin_, jacobian_times), "KINSetJacTimesVecFn", t0);
  apply_euler_newton_options(kin_, options_);  // a new Jacobian every iteration
  // Linear solves to 1e-4 of the Newton residual, not KINSOL's loose default forcing terms:
  // an assembly costs as much as hundreds of GMRES iterations, so few Newton iterations win.
  check(KINSetEtaForm(kin_, KIN_ETACONSTANT), "KINSetEtaForm", t0);
  check(KINSetEtaConstValue(kin_, 1e-4), "KINSetEtaConstValue", t0);
  y_ = y0;
  distributed_instantaneous_flow(system_, t0, y_, yp_, blocks_, options_.linear_solver, ctx_);
  t_ = t0;
  found_.assign(events_.size(), 0);
}

bool DistributedEuler::advance_to(double t_out) {
  if (!kin_) throw SolverError("DistributedEuler::advance_to called before initialize");
  return advance_in_fixed_steps(t_, t_out, options_.dt, events_, y_, [this](double h) { step(h); }, &found_);
}

void DistributedEuler::step(double dt) {
  t_next_ = t_ + dt;
  for (std::size_t k = 0; k < dissipation_.size(); ++k) {
    const CellModel& m = system_.local().cell(static_cast<int>(k));
    dissipation_[k].set_previous_state(
        *m.table, Eigen::Map<const Eigen::Matrix3Xd>(y_.data() + system_.owned_offset(static_cast<int>(k)), 3,
                                                     m.num_vertices()),
        dt);
  }
  // Initial guess: the previous state advanced with the previous velocity.
  double* u = N_VGetArrayPointer(u_);
  for (int i = 0; i < system_.owned_size(); ++i) u[i] = y_[i] + dt * yp_[i];
  check(KINSol(kin_, u_, KIN_LINESEARCH, scale_, scale_), "KINSol", t_next_);
  long setups = 0;  // each preconditioner setup assembles the step Jacobian once
  check(KINGetNumPrecEvals(kin_, &setups), "KINGetNumPrecEvals", t_next_);
  add_euler_step_counters(kin_, setups, dt, stats_);
  for (int i = 0; i < system_.owned_size(); ++i) {
    yp_[i] = (u[i] - y_[i]) / dt;
    y_[i] = u[i];
  }
  for (int p : system_.owned_pressure_dofs()) yp_[p] = 0.0;
  t_ = t_next_;
}

// G_X = d(Phi + E + W_adhesion)/dX - P grad V, G_P = V(X) - V0(t^{n+1}) on the owned rows.
int DistributedEuler::residual(N_Vector u, N_Vector G, void* self) {
  auto* me = static_cast<DistributedEuler*>(self);
  // Non-finite values on any rank are recoverable: the line search backs off.
  return collective_callback(me->comm_, me->callback_error_, [&] {
    me->system_.step_residual(me->t_next_, N_VGetArrayPointer(u), me->dissipation_, N_VGetArrayPointer(G));
    const double* g = N_VGetArrayPointer(G);
    return std::all_of(g, g + me->system_.owned_size(), [](double v) { return std::isfinite(v); });
  });
}

// Every Newton iteration (KINSetMaxSetupCalls 1): the exact step Jacobian at u, for the
// products, and its owned blocks factorised, for the preconditioner.
int DistributedEuler::preconditioner_setup(N_Vector u, N_Vector, N_Vector, N_Vector, void* self) {
  auto* me = static_cast<DistributedEuler*>(self);
  // A singular block is as fatal as a throw: KINSOL has no recovery from a failed setup.
  // Two verdicts, as in DistributedIdaIntegrator::setup: the factorisation may communicate.
  const bool assembled = collective_callback(me->comm_, me->callback_error_, [&] {
                           me->system_.step_matrix(me->t_next_, N_VGetArrayPointer(u), me->dissipation_, me->jacobian_);
                           return true;
                         }) == 0;
  return assembled && collective_callback(me->comm_, me->callback_error_,
                                          [&] { return me->blocks_.factor(me->system_, me->jacobian_); }) == 0
             ? 0
             : -1;
}

int DistributedEuler::preconditioner_solve(N_Vector, N_Vector, N_Vector, N_Vector, N_Vector v, void* self) {
  auto* me = static_cast<DistributedEuler*>(self);
  return collective_callback(me->comm_, me->callback_error_, [&] {
    me->rhs_.assign(N_VGetArrayPointer(v), N_VGetArrayPointer(v) + me->system_.owned_size());
    me->blocks_.solve(me->rhs_.data(), N_VGetArrayPointer(v));  // KINSOL's v is in and out
    return true;
  });
}

int DistributedEuler::jacobian_times(N_Vector v, N_Vector Jv, N_Vector, sunbooleantype* new_u, void* self) {
  auto* me = static_cast<DistributedEuler*>(self);
  *new_u = SUNFALSE;  // the setup of this iterate assembled the Jacobian at u
  return collective_callback(me->comm_, me->callback_error_, [&] {
    me->system_.multiply(me->jacobian_, nullptr, 0.0, N_VGetArrayPointer(v), N_VGetArrayPointer(Jv));
    return true;
  });
}

}  // namespace activesurf
