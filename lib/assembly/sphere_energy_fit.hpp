#pragma once
#include <memory>

#include <Eigen/Dense>

#include "mesh/triangle_mesh.hpp"
#include "subdivision/basis_table.hpp"

namespace activesurf {

// Control points of a sphere chosen for the forces they produce rather than for the points
// their limit surface passes through.
//
// Limit-point interpolation (fit_sphere) puts the limit surface through points of the sphere,
// but near a valence-5 vertex no Loop surface has constant curvature, and that defect (1-5 %
// of H, the same at every level) is what the bending force sees: on an interpolated sphere
// the discrete bending force is almost entirely unbalanced by any uniform pressure, and the
// spurious flow it drives grows under refinement (docs/sphere-flow.md). This fit instead
// moves the control points of `start` to a stationary point of
//   E = gamma A + kappa / 2 int (H - C0)^2 dS   at the sphere's volume 4 pi radius^3 / 3,
// i.e. the discrete surface that a uniform pressure balances exactly under these energies.
// The energies do not see how a surface is parametrised, so tangential moves are held by a
// weak spring (1e-2 of the energy's own stiffness scale gamma + kappa / radius^2) towards
// `start`: the fit keeps the interpolating fit's parametrisation and moves the surface by
// O(h^2) (measured in docs/sphere-flow.md). Newton's method on the constrained problem with
// the terms' exact Hessians; throws std::runtime_error if it does not converge.
struct SphereEnergy {
  double tension = 0;                // uniform gamma
  double kappa = 0;                  // bending modulus
  double spontaneous_curvature = 0;  // C0 (H = 2 / radius on the sphere)
};

struct FittedSphere {
  Eigen::Matrix3Xd positions;
  double pressure = 0;  // the uniform pressure that balances the energy's force
  int iterations = 0;
};

FittedSphere fit_sphere_to_energy(std::shared_ptr<const TriangleMesh> mesh, std::shared_ptr<const BasisTable> table,
                                  const Eigen::Matrix3Xd& start, double radius, const Eigen::Vector3d& centre,
                                  const SphereEnergy& energy);

}  // namespace activesurf
