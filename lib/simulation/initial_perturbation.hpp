#pragma once
// A seeded perturbation of the scenario's initial cells, so that a symmetric start (a lattice
// of identical meshes) does not keep its symmetry to round-off: each cell's control mesh
// turned by a random rotation, and its control points moved along their radial directions.
#include <Eigen/Dense>
#include <cstdint>

#include "subdivision/basis_table.hpp"

namespace activesurf {

struct InitialPerturbation {
  double amplitude = 0;  // relative radial noise: each point moved by amplitude * u, u uniform in [-1, 1]
  bool rotate = false;   // each cell's mesh turned by a rotation uniform on SO(3)
  std::uint64_t seed = 1;
  bool active() const { return amplitude > 0 || rotate; }
};

// A rotation uniform on SO(3) for cell `cell` (a pure function of seed and cell).
Eigen::Matrix3d initial_rotation(std::uint64_t seed, std::uint64_t cell);

// Cell `cell` on the unit sphere (control points `positions`, centre 0, before the cell's
// semi-axes and centre are applied): turned when asked (so is `material`, the points its
// tension pattern is sampled at: the pattern stays where the scenario put it), then each point
// moved radially by the noise, then the whole net scaled about 0 back to its unperturbed volume
// (the perturbation must not change the cell's target volume).
void perturb_initial_cell(Eigen::Matrix3Xd& positions, Eigen::Matrix3Xd& material, const BasisTable& table,
                          const InitialPerturbation& p, std::uint64_t cell);

}  // namespace activesurf
