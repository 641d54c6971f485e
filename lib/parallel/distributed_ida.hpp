#pragma once
#include <memory>
#include <string>
#include <vector>

#include "parallel/owned_preconditioner.hpp"
#include "integrators/ida_integrator.hpp"
#include "parallel/distributed_integrator.hpp"
#include "parallel/distributed_system.hpp"

namespace activesurf {

// SUNDIALS IDA on cells distributed over MPI ranks (docs/design.md §4): the state is a parallel
// N_Vector (NVECTOR_PARALLEL; each rank's part is its owned vector), the Newton systems are
// solved by GMRES (SPGMR, right preconditioned) whose products are the exact assembled
// Jacobian — owned rows times owned and ghost columns, ghost entries exchanged — and whose
// preconditioner is factorised on each rank without communication (OwnedPreconditioner): the
// rank's whole owned block by default, or each owned cell's own block. At every preconditioner setup the two parts dF/dy and dF/dydot are
// assembled, so a product uses the current c_j exactly (dF/dy + c_j dF/dydot) while the
// blocks keep the c_j of their factorisation, as IDA's modified Newton expects.
// Norms, roots and step decisions are IDA's own global reductions; a callback failing on one
// rank fails on all (its flag is reduced), so the ranks never disagree.
//
// The caller drives the contact list as in the serial runs: an event function with the
// system's contact_margin, and DistributedSystem::update_contacts when it fires; the next
// advance_to notices a changed pattern and carries the last setup's matrix onto it
// (DistributedSystem::carry_over), keeping the preconditioner (except the overlap's) until
// IDA asks for a new one.
class DistributedIdaIntegrator : public DistributedIntegrator {
 public:
  DistributedIdaIntegrator(DistributedSystem& system, IdaOptions options);
  ~DistributedIdaIntegrator() override;
  DistributedIdaIntegrator(const DistributedIdaIntegrator&) = delete;
  DistributedIdaIntegrator& operator=(const DistributedIdaIntegrator&) = delete;

  // y0: this rank's owned vector. The consistent rates and pressures come from the
  // instantaneous flow (solved with the same GMRES to 1e-12), then IDACalcIC.
  void initialize(double t0, const std::vector<double>& y0) override;
  bool advance_to(double t_out) override;
  void set_event_functions(std::vector<EventFunction> g) override;
  double time() const override { return t_; }
  const std::vector<double>& state() const override { return y_; }
  const std::vector<double>& state_derivative() const override { return yp_; }
  // Global counters (the same on every rank); jacobian_evaluations counts the assemblies (at
  // the preconditioner setups, and after a contact change whose values could not be carried),
  // linear_iterations GMRES's.
  SolverStatistics statistics() const override;
  // After advance_to returned true: which event functions crossed zero (IDAGetRootInfo).
  std::vector<int> events_found() const override;

 private:
  static int residual(double t, N_Vector y, N_Vector yp, N_Vector r, void* self);
  static int roots(double t, N_Vector y, N_Vector yp, double* g, void* self);
  static int preconditioner_setup(double t, N_Vector y, N_Vector yp, N_Vector r, double cj, void* self);
  static int preconditioner_solve(double t, N_Vector y, N_Vector yp, N_Vector r, N_Vector in, N_Vector out, double cj,
                                  double delta, void* self);
  static int jacobian_times(double t, N_Vector y, N_Vector yp, N_Vector r, N_Vector v, N_Vector Jv, double cj,
                            void* self, N_Vector, N_Vector);
  // Assembles dF/dy and dF/dydot at (t, y, yp) for the products; false when that failed on
  // any rank.
  bool assemble(double t, const double* y, const double* yp);
  // assemble, then factorise the preconditioner of dF/dy + cj dF/dydot; false when a block
  // is singular on any rank.
  bool setup(double t, const double* y, const double* yp, double cj);
  void check(int code, const char* call, double t) const;
  void create(double t0);
  void free_memory();

  DistributedSystem& system_;
  IdaOptions options_;
  MPI_Comm comm_;
  SUNContext ctx_ = nullptr;
  N_Vector y_nv_ = nullptr, yp_nv_ = nullptr, id_nv_ = nullptr;
  void* mem_ = nullptr;
  SUNLinearSolver gmres_ = nullptr;
  std::vector<double> dF_dy_, dF_dydot_, newton_;  // local pattern values
  OwnedPreconditioner blocks_;
  double setup_t_ = 0, setup_cj_ = 1;
  long pattern_epoch_ = -1;
  long assemblies_ = 0, factorisations_ = 0;
  std::vector<EventFunction> events_;
  bool events_changed_ = true;
  double t_ = 0;
  std::vector<double> y_, yp_;
  std::string callback_error_, sundials_message_;
};

}  // namespace activesurf
