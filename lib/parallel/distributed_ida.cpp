#include "parallel/distributed_ida.hpp"

#include <ida/ida.h>
#include <nvector/nvector_parallel.h>
#include <sunlinsol/sunlinsol_spgmr.h>

#include <algorithm>
#include <cmath>
#include <exception>

#include "integrators/sundials_messages.hpp"
#include "parallel/distributed_support.hpp"

namespace activesurf {
DistributedIdaIntegrator::DistributedIdaIntegrator(DistributedSystem& system, IdaOptions options)
    : system_(system),
      options_(options),
      comm_(system.comm()),
      blocks_(options.linear_solver.distributed_blocks, options.linear_solver.petsc_options) {
  check_sundials(SUNContext_Create(&comm_, &ctx_), "SUNContext_Create");
}

DistributedIdaIntegrator::~DistributedIdaIntegrator() {
  free_memory();
  if (ctx_) SUNContext_Free(&ctx_);
}

void DistributedIdaIntegrator::free_memory() {
  if (mem_) IDAFree(&mem_);
  if (gmres_) SUNLinSolFree(gmres_);
  for (N_Vector* v : {&y_nv_, &yp_nv_, &id_nv_})
    if (*v) {
      N_VDestroy(*v);
      *v = nullptr;
    }
  mem_ = nullptr;
  gmres_ = nullptr;
}

void DistributedIdaIntegrator::check(int code, const char* call, double t) const {
  if (code >= 0) return;
  throw SolverError(solver_failure(std::string(call) + " failed at t = " + std::to_string(t),
                                   take_flag_name(IDAGetReturnFlagName(code)), callback_error_, sundials_message_));
}

void DistributedIdaIntegrator::set_event_functions(std::vector<EventFunction> g) {
  events_ = std::move(g);
  events_changed_ = true;
}

int DistributedIdaIntegrator::residual(double t, N_Vector y, N_Vector yp, N_Vector r, void* self) {
  auto* me = static_cast<DistributedIdaIntegrator*>(self);
  // A degenerate trial surface (non-finite values) on any rank: IDA cuts the step on every rank.
  return collective_callback(me->comm_, me->callback_error_, [&] {
    me->system_.residual(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), N_VGetArrayPointer(r));
    const double* f = N_VGetArrayPointer(r);
    return std::all_of(f, f + me->system_.owned_size(), [](double v) { return std::isfinite(v); });
  });
}

int DistributedIdaIntegrator::roots(double, N_Vector y, N_Vector, double* g, void* self) {
  auto* me = static_cast<DistributedIdaIntegrator*>(self);
  for (std::size_t k = 0; k < me->events_.size(); ++k) g[k] = me->events_[k](N_VGetArrayPointer(y));
  return 0;
}

bool DistributedIdaIntegrator::assemble(double t, const double* y, const double* yp) {
  return collective_callback(comm_, callback_error_, [&] {
    system_.matrix(t, y, yp, 1.0, 0.0, dF_dy_);     // dF/dX + dF/dP
    system_.matrix(t, y, yp, 0.0, 1.0, dF_dydot_);  // dF/dXdot + dF/dP
    // dF/dP is in both: keep it only in dF/dy.
    const SparsePattern& p = system_.local().pattern();
    const std::vector<int> pressures = system_.owned_pressure_dofs();
    for (int i = 0; i < system_.owned_size(); ++i)
      for (auto e = p.row_ptr[i]; e < p.row_ptr[i + 1]; ++e)
        if (std::binary_search(pressures.begin(), pressures.end(), static_cast<int>(p.cols[e]))) dF_dydot_[e] = 0;
    ++assemblies_;
    pattern_epoch_ = system_.pattern_epoch();
    return true;
  }) == 0;
}

bool DistributedIdaIntegrator::setup(double t, const double* y, const double* yp, double cj) {
  // Two verdicts: the factorisation may talk to the neighbours (the overlap's rows), so no
  // rank enters it while another has failed in the assembly.
  if (!assemble(t, y, yp)) return false;
  newton_.resize(dF_dy_.size());
  for (std::size_t e = 0; e < newton_.size(); ++e) newton_[e] = dF_dy_[e] + cj * dF_dydot_[e];
  setup_t_ = t;
  setup_cj_ = cj;
  ++factorisations_;
  return collective_callback(comm_, callback_error_, [&] { return blocks_.factor(system_, newton_); }) == 0;
}

int DistributedIdaIntegrator::preconditioner_setup(double t, N_Vector y, N_Vector yp, N_Vector, double cj, void* self) {
  auto* me = static_cast<DistributedIdaIntegrator*>(self);
  return me->setup(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), cj) ? 0 : 1;  // 1: IDA may retry
}

int DistributedIdaIntegrator::preconditioner_solve(double, N_Vector, N_Vector, N_Vector, N_Vector in, N_Vector out,
                                                   double, double, void* self) {
  auto* me = static_cast<DistributedIdaIntegrator*>(self);
  return collective_callback(me->comm_, me->callback_error_, [&] {
    me->blocks_.solve(N_VGetArrayPointer(in), N_VGetArrayPointer(out));
    return true;
  });
}

int DistributedIdaIntegrator::jacobian_times(double, N_Vector, N_Vector, N_Vector, N_Vector v, N_Vector Jv, double cj,
                                             void* self, N_Vector, N_Vector) {
  auto* me = static_cast<DistributedIdaIntegrator*>(self);
  return collective_callback(me->comm_, me->callback_error_, [&] {
    me->system_.multiply(me->dF_dy_, &me->dF_dydot_, cj, N_VGetArrayPointer(v), N_VGetArrayPointer(Jv));
    return true;
  });
}

void DistributedIdaIntegrator::create(double t0) {
  y_nv_ = new_owned_vector(system_, ctx_);
  yp_nv_ = check_created(N_VClone(y_nv_), "N_VClone");
  id_nv_ = check_created(N_VClone(y_nv_), "N_VClone");
  const std::vector<double> id = system_.differential_mask();
  std::copy(id.begin(), id.end(), N_VGetArrayPointer(id_nv_));
  std::copy(y_.begin(), y_.end(), N_VGetArrayPointer(y_nv_));
  std::copy(yp_.begin(), yp_.end(), N_VGetArrayPointer(yp_nv_));
  mem_ = check_created(IDACreate(ctx_), "IDACreate");
  check(IDASetErrHandlerFn(mem_, keep_sundials_message, &sundials_message_), "IDASetErrHandlerFn", t0);
  check(IDAInit(mem_, residual, t0, y_nv_, yp_nv_), "IDAInit", t0);
  check(IDASetUserData(mem_, this), "IDASetUserData", t0);
  check(IDASStolerances(mem_, options_.relative_tolerance, options_.absolute_tolerance), "IDASStolerances", t0);
  check(IDASetId(mem_, id_nv_), "IDASetId", t0);
  gmres_ = check_created(SUNLinSol_SPGMR(y_nv_, SUN_PREC_RIGHT, options_.linear_solver.krylov_dimension, ctx_),
                         "SUNLinSol_SPGMR");
  check_sundials(SUNLinSol_SPGMRSetMaxRestarts(gmres_, options_.linear_solver.krylov_restarts),
                 "SUNLinSol_SPGMRSetMaxRestarts");
  check(IDASetLinearSolver(mem_, gmres_, nullptr), "IDASetLinearSolver", t0);
  check(IDASetPreconditioner(mem_, preconditioner_setup, preconditioner_solve), "IDASetPreconditioner", t0);
  check(IDASetJacTimes(mem_, nullptr, jacobian_times), "IDASetJacTimes", t0);
  apply_ida_options(mem_, options_);
  events_changed_ = true;
}

void DistributedIdaIntegrator::initialize(double t0, const std::vector<double>& y0) {
  if (static_cast<int>(y0.size()) != system_.owned_size())
    throw SolverError("DistributedIdaIntegrator::initialize: the owned state has " + std::to_string(y0.size()) +
                      " entries, this rank's cells " + std::to_string(system_.owned_size()));
  free_memory();  // a new start: a new IDA (the owned cells may have changed)
  y_ = y0;
  distributed_instantaneous_flow(system_, t0, y_, yp_, blocks_, options_.linear_solver, ctx_);
  create(t0);
  const IdaCheck checked = [this](int code, const char* call, double t) { check(code, call, t); };
  if (events_changed_) {
    set_falling_roots(mem_, static_cast<int>(events_.size()), roots, t0, checked);
    events_changed_ = false;
  }
  calc_consistent_start(mem_, t0, y_nv_, yp_nv_, checked);
  t_ = t0;
  const double* y = N_VGetArrayPointer(y_nv_);
  const double* yp = N_VGetArrayPointer(yp_nv_);
  y_.assign(y, y + system_.owned_size());
  yp_.assign(yp, yp + system_.owned_size());
}

bool DistributedIdaIntegrator::advance_to(double t_out) {
  if (!mem_) throw SolverError("DistributedIdaIntegrator::advance_to called before initialize");
  if (!(t_out > t_)) return false;
  // A new contact pattern on any rank. The products go on with the Jacobian of IDA's last
  // setup, its values carried onto the new pattern (what the serial direct path does with
  // its kept factors), and the factorisation still preconditions (the owned unknowns are the
  // same): both until IDA's own next setup, as between any two setups. The overlap's
  // subdomains are made of the ghosts, which changed: it is set up again; so is every rank's
  // matrix (the assembly is collective) where one rank's values were too old to carry.
  if (pattern_epoch_ >= 0 && failed_on_any_rank(comm_, pattern_epoch_ == system_.pattern_epoch())) {
    bool ok = true;
    if (blocks_.kind() == OwnedBlocks::overlap) ok = setup(t_, y_.data(), yp_.data(), setup_cj_);
    else if (failed_on_any_rank(comm_, system_.carry_over(pattern_epoch_, {&dF_dy_, &dF_dydot_})))
      ok = assemble(t_, y_.data(), yp_.data());
    if (!ok)
      throw SolverError("the preconditioner setup after a contact change failed at t = " + std::to_string(t_) + ": " +
                        callback_error_);
    pattern_epoch_ = system_.pattern_epoch();
  }
  if (options_.stop_at_outputs) check(IDASetStopTime(mem_, t_out), "IDASetStopTime", t_);
  double t_reached = t_;
  const bool root = solve_until(mem_, t_out, y_nv_, yp_nv_, t_reached,
                                [this](int code, const char* call, double t) { check(code, call, t); });
  t_ = root ? t_reached : t_out;
  const double* y = N_VGetArrayPointer(y_nv_);
  const double* yp = N_VGetArrayPointer(yp_nv_);
  y_.assign(y, y + system_.owned_size());
  yp_.assign(yp, yp + system_.owned_size());
  return root;
}

std::vector<int> DistributedIdaIntegrator::events_found() const {
  std::vector<int> found(events_.size(), 0);
  if (mem_ && !found.empty()) check(IDAGetRootInfo(mem_, found.data()), "IDAGetRootInfo", t_);
  return found;
}

SolverStatistics DistributedIdaIntegrator::statistics() const {
  if (!mem_) return {};
  SolverStatistics s = read_ida_counters(mem_);
  s.jacobian_evaluations = assemblies_;  // matrix-free for IDA: our preconditioner setups assemble
  s.linear_setups = factorisations_;     // (and after a contact change, where not carried over)
  return s;
}

}  // namespace activesurf
