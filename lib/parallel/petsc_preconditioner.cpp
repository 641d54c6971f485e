#include "parallel/petsc_preconditioner.hpp"

#include <petscksp.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>

#include "assembly/sundials_support.hpp"  // SolverError
#include "parallel/mpi_check.hpp"

namespace activesurf {
namespace {

// PETSc's first message of its latest error (an unknown solver type, a malformed option),
// kept by our error handler instead of PETSc's page of traceback on stderr, for the one line
// our error names.
std::string& last_petsc_message() {
  static std::string message;
  return message;
}

PetscErrorCode keep_message(MPI_Comm, int, const char*, const char*, PetscErrorCode code, PetscErrorType kind,
                            const char* message, void*) {
  if (kind == PETSC_ERROR_INITIAL) last_petsc_message() = message ? message : "";
  return code;
}

void check_petsc(PetscErrorCode code, const char* call) {
  if (code == 0) return;
  const std::string& why = last_petsc_message();
  throw SolverError(std::string("PETSc: ") + call + " failed (error code " + std::to_string(code) + ")" +
                    (why.empty() ? "" : ": " + why));
}

// PETSc is initialised once per process, after MPI (then it leaves MPI_Finalize to us), and
// reads its options from PETSC_OPTIONS. It is not finalised: its objects are freed by ours.
void initialise_petsc() {
  static const bool initialised = [] {
    PetscBool done = PETSC_FALSE;
    check_petsc(PetscInitialized(&done), "PetscInitialized");
    if (!done) check_petsc(PetscInitializeNoArguments(), "PetscInitializeNoArguments");
    check_petsc(PetscPushErrorHandler(keep_message, nullptr), "PetscPushErrorHandler");
    return true;
  }();
  (void)initialised;
}

// The option names of a PETSc option string, by PETSc's own parser: a database of these
// options alone, all of them unread, so "left" lists every name (without its '-').
std::vector<std::string> option_names(const std::string& options) {
  PetscOptions parsed = nullptr;
  check_petsc(PetscOptionsCreate(&parsed), "PetscOptionsCreate");
  check_petsc(PetscOptionsInsertString(parsed, options.c_str()), "PetscOptionsInsertString (integrator.petsc_options)");
  PetscInt n = 0;
  char **names = nullptr, **values = nullptr;
  check_petsc(PetscOptionsLeftGet(parsed, &n, &names, &values), "PetscOptionsLeftGet");
  std::vector<std::string> out(names, names + n);
  check_petsc(PetscOptionsLeftRestore(parsed, &n, &names, &values), "PetscOptionsLeftRestore");
  check_petsc(PetscOptionsDestroy(&parsed), "PetscOptionsDestroy");
  return out;
}

// Our options that PETSc never read (misspelt, or not an option of the chosen preconditioner)
// would be silently ignored: refused instead, once the preconditioner is set up (the
// subdomain solvers read theirs only then). Not where the environment's PETSC_OPTIONS are
// set: they may choose another preconditioner, leaving ours unread on purpose (PETSc's own
// -options_left reports there).
void refuse_unused(const std::string& options) {
  std::string unused;
  for (const std::string& name : option_names(options)) {
    PetscBool used = PETSC_FALSE;
    check_petsc(PetscOptionsUsed(nullptr, name.c_str(), &used), "PetscOptionsUsed");
    if (!used) unused += (unused.empty() ? "-" : ", -") + name;
  }
  if (!unused.empty())
    throw SolverError("integrator.petsc_options: PETSc did not use " + unused +
                      " (misspelt, or not an option of the chosen preconditioner)");
}

}  // namespace

bool petsc_built() { return true; }

struct PetscPreconditioner::State {
  std::shared_ptr<const BlockPattern> pattern_of;
  Mat A = nullptr;
  PC pc = nullptr;
  Vec r = nullptr, z = nullptr;
  IS positions = nullptr, pressures = nullptr;

  void clear() {
    if (pc) PCDestroy(&pc);
    if (A) MatDestroy(&A);
    if (r) VecDestroy(&r);
    if (z) VecDestroy(&z);
    if (positions) ISDestroy(&positions);
    if (pressures) ISDestroy(&pressures);
  }
  ~State() { clear(); }
};

PetscPreconditioner::PetscPreconditioner(std::string options)
    : state_(std::make_unique<State>()), options_(std::move(options)) {
  initialise_petsc();
}
PetscPreconditioner::~PetscPreconditioner() = default;

bool PetscPreconditioner::factor(DistributedSystem& system, const std::vector<double>& values) {
  State& s = *state_;
  const MechanicsSystem& local = system.local();
  const MPI_Comm comm = system.comm();
  const char* env = std::getenv("PETSC_OPTIONS");
  const bool created = s.pattern_of != local.block_pattern();
  if (created) {
    s.clear();
    s.pattern_of = local.block_pattern();
    // PETSc's numbering: each rank's owned unknowns contiguous, ranks in order (the global
    // layout interleaves the ranks' cells).
    const int cells = system.num_cells();
    std::vector<long> rank_start(system.ranks() + 1, 0), petsc_first(cells);
    for (int c = 0; c < cells; ++c) rank_start[system.owner(c) + 1] += system.global_first_dof(c + 1) - system.global_first_dof(c);
    for (int q = 0; q < system.ranks(); ++q) rank_start[q + 1] += rank_start[q];
    std::vector<long> running(rank_start.begin(), rank_start.end() - 1);
    for (int c = 0; c < cells; ++c) {
      petsc_first[c] = running[system.owner(c)];
      running[system.owner(c)] += system.global_first_dof(c + 1) - system.global_first_dof(c);
    }
    auto petsc_index = [&](int local_dof) {
      const long g = system.global_dof(local_dof);
      const int c = system.cell_of_global_dof(g);
      return static_cast<PetscInt>(petsc_first[c] + (g - system.global_first_dof(c)));
    };
    const SparsePattern& p = local.pattern();
    const int n = system.owned_size();
    // The owned rows' entries are the first of the local values.
    const auto entries = static_cast<PetscInt>(p.row_ptr[n]);
    std::vector<PetscInt> rows(entries), cols(entries);
    for (int i = 0; i < n; ++i)
      for (auto e = p.row_ptr[i]; e < p.row_ptr[i + 1]; ++e) {
        rows[e] = petsc_index(i);
        cols[e] = petsc_index(static_cast<int>(p.cols[e]));
      }
    check_petsc(MatCreate(comm, &s.A), "MatCreate");
    check_petsc(MatSetSizes(s.A, n, n, PETSC_DETERMINE, PETSC_DETERMINE), "MatSetSizes");
    check_petsc(MatSetType(s.A, MATAIJ), "MatSetType");
    check_petsc(MatSetPreallocationCOO(s.A, entries, rows.data(), cols.data()), "MatSetPreallocationCOO");
    check_petsc(VecCreateMPIWithArray(comm, 1, n, PETSC_DECIDE, nullptr, &s.r), "VecCreateMPIWithArray");
    check_petsc(VecCreateMPIWithArray(comm, 1, n, PETSC_DECIDE, nullptr, &s.z), "VecCreateMPIWithArray");
    // The two fields, for -pc_type fieldsplit (the pressures are the volume constraints'
    // multipliers: their diagonal block is zero).
    std::vector<PetscInt> x, pr;
    const std::vector<int> pressure_dofs = system.owned_pressure_dofs();
    for (int i = 0, k = 0; i < n; ++i) {
      if (k < static_cast<int>(pressure_dofs.size()) && pressure_dofs[k] == i) {
        pr.push_back(petsc_index(i));
        ++k;
      } else {
        x.push_back(petsc_index(i));
      }
    }
    check_petsc(ISCreateGeneral(comm, static_cast<PetscInt>(x.size()), x.data(), PETSC_COPY_VALUES, &s.positions), "ISCreateGeneral");
    check_petsc(ISCreateGeneral(comm, static_cast<PetscInt>(pr.size()), pr.data(), PETSC_COPY_VALUES, &s.pressures), "ISCreateGeneral");
    // PETSc keeps one options database per process: ours, then the environment's, so that
    // two preconditioners of one process (tests) do not see each other's settings.
    check_petsc(PetscOptionsClear(nullptr), "PetscOptionsClear");
    check_petsc(PetscOptionsInsertString(nullptr, options_.c_str()), "PetscOptionsInsertString (the options)");
    if (env) check_petsc(PetscOptionsInsertString(nullptr, env), "PetscOptionsInsertString (PETSC_OPTIONS)");
    check_petsc(PCCreate(comm, &s.pc), "PCCreate");
    check_petsc(PCSetFromOptions(s.pc), "PCSetFromOptions (integrator.petsc_options, PETSC_OPTIONS)");
    PetscBool split = PETSC_FALSE;
    check_petsc(PetscObjectTypeCompare(reinterpret_cast<PetscObject>(s.pc), PCFIELDSPLIT, &split), "PetscObjectTypeCompare");
    if (split) {
      check_petsc(PCFieldSplitSetIS(s.pc, "x", s.positions), "PCFieldSplitSetIS");
      check_petsc(PCFieldSplitSetIS(s.pc, "p", s.pressures), "PCFieldSplitSetIS");
    }
  }
  check_petsc(MatSetValuesCOO(s.A, values.data(), INSERT_VALUES), "MatSetValuesCOO");
  check_petsc(PCSetOperators(s.pc, s.A, s.A), "PCSetOperators");
  // PCSetUpOnBlocks: the subdomain solvers (GASM's, block Jacobi's) factorise here, not at
  // the first solve. A failed factorisation is a failed reason, not an error code; an error
  // code is a wrong option or a PETSc without the solver named.
  check_petsc(PCSetUp(s.pc), "PCSetUp (integrator.petsc_options, PETSC_OPTIONS)");
  check_petsc(PCSetUpOnBlocks(s.pc), "PCSetUpOnBlocks");
  if (created && (!env || !*env)) refuse_unused(options_);
  PCFailedReason reason = PC_NOERROR;
  check_petsc(PCGetFailedReasonRank(s.pc, &reason), "PCGetFailedReasonRank");
  int failed = reason != PC_NOERROR ? 1 : 0;
  check_mpi(MPI_Allreduce(MPI_IN_PLACE, &failed, 1, MPI_INT, MPI_MAX, comm), "MPI_Allreduce (the PETSc setup's verdict)");
  return failed == 0;
}

void PetscPreconditioner::solve(const double* r, double* z) const {
  State& s = *state_;
  check_petsc(VecPlaceArray(s.r, r), "VecPlaceArray");
  check_petsc(VecPlaceArray(s.z, z), "VecPlaceArray");
  check_petsc(PCApply(s.pc, s.r, s.z), "PCApply");
  check_petsc(VecResetArray(s.r), "VecResetArray");
  check_petsc(VecResetArray(s.z), "VecResetArray");
}

std::string PetscPreconditioner::describe() const {
  if (!state_->pc) return "(not set up)";
  char* text = nullptr;
  size_t size = 0;
  FILE* f = open_memstream(&text, &size);
  PetscViewer viewer = nullptr;
  PetscViewerASCIIOpenWithFILE(PetscObjectComm(reinterpret_cast<PetscObject>(state_->pc)), f, &viewer);
  PCView(state_->pc, viewer);
  PetscViewerDestroy(&viewer);
  std::fclose(f);
  std::string out = text ? text : "";
  std::free(text);
  return out;
}

}  // namespace activesurf
