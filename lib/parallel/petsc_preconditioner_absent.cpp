// PetscPreconditioner in a build without PETSc (lib/parallel/CMakeLists.txt): it cannot be
// made, and says so; the other members are never reached.
#include <stdexcept>

#include "parallel/petsc_preconditioner.hpp"

namespace activesurf {

bool petsc_built() { return false; }

struct PetscPreconditioner::State {};

PetscPreconditioner::PetscPreconditioner(std::string) {
  throw std::invalid_argument("petsc: this build has no PETSc (install libpetsc-real-dev and configure again)");
}
PetscPreconditioner::~PetscPreconditioner() = default;
bool PetscPreconditioner::factor(DistributedSystem&, const std::vector<double>&) { return false; }
void PetscPreconditioner::solve(const double*, double*) const {}
std::string PetscPreconditioner::describe() const { return {}; }

}  // namespace activesurf
