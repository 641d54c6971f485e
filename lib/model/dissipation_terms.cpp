#include "model/dissipation_terms.hpp"

#include <stdexcept>

namespace activesurf {

DissipationTerm::DissipationTerm(double viscosity, double friction) : eta_(viscosity), xi_(friction) {
  if (!(viscosity >= 0) || !(friction >= 0) || viscosity + friction <= 0)
    throw std::invalid_argument("viscosity and friction must be >= 0 and not both zero");
}

double DissipationTerm::element_dissipation(const BasisTable& table, int e, const Positions& X,
                                            const Positions& V) const {
  return integrate_element_value<9>(table, e, X, &V,
                                    [this](const auto& z, int el, int q) { return density(z, el, q); });
}

ElementDerivatives DissipationTerm::element_derivatives(const BasisTable& table, int e, const Positions& X,
                                                        const Positions& V) const {
  return integrate_element<9>(table, e, X, &V,
                              [this](const auto& z, int el, int q) { return density(z, el, q); });
}

}  // namespace activesurf
