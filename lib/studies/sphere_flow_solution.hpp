#pragma once
#include <Eigen/Dense>
#include <vector>

#include "model/spherical_harmonics.hpp"

namespace activesurf {

// Analytic instantaneous flow on a sphere of radius l with a tension pattern, imposed
// pressure P, viscosity eta, friction xi, bending kappa and spontaneous curvature C0 (paper
// Sec. 3.1, Eqs. 32-35; rederived in docs/sphere-flow.md). The pattern coefficients use
// harmonics orthonormal on the sphere of radius l, Y_l = Y / l with Y of
// spherical_harmonics.hpp: gamma(x) = sum gamma_Aa Y_A^a(x / |x|) / l.
struct SphereFlowParameters {
  double radius = 1, eta = 1, xi = 0, kappa = 0, c0 = 0, pressure = 0;
  std::vector<HarmonicCoefficient> tension;
};

class SphereFlowSolution {
 public:
  explicit SphereFlowSolution(SphereFlowParameters p);
  // Velocity at the point of the sphere in direction d (from its centre).
  Eigen::Vector3d velocity(const Eigen::Vector3d& d) const;
  // Coefficients of the potential phi and normal velocity v_n (same convention as tension).
  const std::vector<HarmonicCoefficient>& phi() const { return phi_; }
  const std::vector<HarmonicCoefficient>& normal_velocity() const { return vn_; }

 private:
  SphereFlowParameters p_;
  std::vector<HarmonicCoefficient> phi_, vn_;
};

}  // namespace activesurf
