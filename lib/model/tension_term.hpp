#pragma once
#include <vector>

#include "model/element_integrator.hpp"

namespace activesurf {

// Active tension: energy E = int gamma dS, so the tension tensor is gamma g^ij (paper Eq. 3).
// gamma is a material field: one value per quadrature point of the reference configuration
// (uniform, or sampled from a spherical-harmonic pattern on the initial sphere), carried
// with the material points because the basis table is Lagrangian.
class TensionTerm {
 public:
  TensionTerm(const BasisTable& table, double uniform_gamma);
  TensionTerm(const BasisTable& table, std::vector<double> gamma_at_points);

  static constexpr std::array<int, 2> active_slots = {1, 2};  // e_1, e_2

  template <typename T>
  T density(const PointVariables<T>& z, int e, int q) const {
    const Vec3<T> n = cross(z.e1(), z.e2());
    using std::sqrt;
    return gamma_[static_cast<std::size_t>(e) * points_ + q] * sqrt(dot(n, n));
  }


 private:
  int points_;
  std::vector<double> gamma_;
};

}  // namespace activesurf
