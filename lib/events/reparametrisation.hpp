#pragma once
#include <Eigen/Dense>

#include "subdivision/basis_table.hpp"

namespace activesurf {

struct ReparametrisationOptions {
  double mu = 1.0, lambda = 1.0;  // weights of I_e and (J_e - 1)^2 in the mesh energy
  double tolerance = 1e-2;        // stop when the mesh velocity is this fraction of its first value
  int max_iterations = 100;
  double max_move = 0.05;         // largest vertex move per pseudo-step, in mean edge lengths
};

struct ReparametrisationReport {
  int iterations = 0;
  double energy_before = 0, energy_after = 0;
  double max_I_before = 0, max_I_after = 0;
};

// Paper Sec. 2.3: moves the control points tangentially to the limit surface to lower the
// mesh energy, by pseudo-time steps of Eqs. 30-31: the mesh velocity v = sum V_a B_a and a
// normal-pressure field p = sum p_a B_a solve
//   dF_mesh/dX_a + int (v + p n) B_a dS = 0,   int (v . n) B_a dS = 0,
// (normal flow zero in the finite-element sense), and X <- X + dt V with dt limited so no
// vertex moves more than `max_move` mean edge lengths. Stops when |V|_inf has fallen below
// `tolerance` times its first value (the paper's |dF_mesh/dX|_inf criterion does not apply
// as stated: at the constrained minimum dF_mesh/dX is balanced by the normal pressure).
//
// `material` (optional, 3 x N) is a vector field carried by the material points, stored as
// coefficients of the basis (e.g. the material coordinates of a tension pattern): it is
// advected back along the mesh motion, so it still describes the same material points.
ReparametrisationReport reparametrise(const TriangleMesh& mesh, const BasisTable& table, Eigen::Matrix3Xd& X,
                                      const ReparametrisationOptions& options, Eigen::Matrix3Xd* material = nullptr);

}  // namespace activesurf
