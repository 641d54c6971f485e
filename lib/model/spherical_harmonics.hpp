#pragma once
#include <Eigen/Dense>
#include <vector>

namespace activesurf {

// Real spherical harmonics Y_A^a on the unit sphere, orthonormal (int Y_A^a Y_B^b dOmega =
// delta_AB delta_ab), WITHOUT the Condon-Shortley phase (-1)^a:
//   a = 0:  Y = N_A0 P_A^0(cos theta)
//   a > 0:  Y = sqrt(2) N_Aa P_A^a(cos theta) cos(a phi)
//   a < 0:  Y = sqrt(2) N_A|a| P_A^|a|(cos theta) sin(|a| phi)
// with N_Aa = sqrt((2A + 1) / (4 pi) (A - a)! / (A + a)!) and P_A^a(x) = (1 - x^2)^{a/2}
// d^a/dx^a P_A(x) (positive for small theta). theta is measured from +z, phi from +x towards +y.
struct HarmonicValue {
  double value = 0;
  Eigen::Vector3d surface_gradient = Eigen::Vector3d::Zero();  // on the unit sphere, tangent
};

HarmonicValue real_spherical_harmonic(int A, int a, const Eigen::Vector3d& direction);

// The highest degree a tension pattern may have: a level-6 cell (40,962 vertices) resolves
// degrees up to ~sqrt(N) = 200; beyond, a degree is a typo (and evaluating it takes minutes).
inline constexpr int kMaxPatternDegree = 200;

// A field sum_{A,a} c_Aa Y_A^a(x / |x|) given by its coefficients.
struct HarmonicCoefficient {
  int A, a;
  double value;
};
double evaluate_harmonic_series(const std::vector<HarmonicCoefficient>& series, const Eigen::Vector3d& direction);

// A tension pattern on a sphere of radius l at direction d from its centre: the coefficients
// are of harmonics orthonormal on that sphere, Y / l, so gamma(d) = sum c_Aa Y_A^a(d / |d|) / l.
double pattern_tension(const std::vector<HarmonicCoefficient>& pattern, double radius, const Eigen::Vector3d& d);
// The pattern's uniform part: its A = 0 terms (empty when it has none).
std::vector<HarmonicCoefficient> uniform_part(const std::vector<HarmonicCoefficient>& pattern);
// The tension of that uniform part on a sphere of this radius (0 when it has none).
double uniform_tension(const std::vector<HarmonicCoefficient>& pattern, double radius);

}  // namespace activesurf
