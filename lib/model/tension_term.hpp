#pragma once
#include <vector>

#include "model/element_integrator.hpp"
#include "model/invariant_chain.hpp"

namespace activesurf {

// Active tension: energy E = int gamma dS, so the tension tensor is gamma g^ij (paper Eq. 3).
// gamma is a material field: one value per quadrature point of the reference configuration
// (uniform, or sampled from a spherical-harmonic pattern on the initial sphere), carried
// with the material points because the basis table is Lagrangian.
// Density gamma |e_1 x e_2| = gamma sqrt(det g), written in the metric invariants.
class TensionTerm : public InvariantTerm<TensionTerm, TermRole::energy> {
 public:
  TensionTerm(const BasisTable& table, double uniform_gamma);
  TensionTerm(const BasisTable& table, std::vector<double> gamma_at_points);

  static constexpr std::array<int, 2> active_slots = {1, 2};  // e_1, e_2
  static constexpr std::array<Invariant, 3> invariants = {dot_of(1, 1), dot_of(1, 2), dot_of(2, 2)};

  template <typename T>
  T of_invariants(const std::array<T, 3>& g, int e, int q) const {
    using std::sqrt;
    return gamma_[static_cast<std::size_t>(e) * points_ + q] * sqrt(g[0] * g[2] - g[1] * g[1]);
  }

 private:
  int points_;
  std::vector<double> gamma_;
};

}  // namespace activesurf
