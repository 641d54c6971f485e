#include "model/dissipation_terms.hpp"

#include <stdexcept>

namespace activesurf {

DissipationTerm::DissipationTerm(double viscosity, double friction) : eta_(viscosity), xi_(friction) {
  if (!(viscosity >= 0) || !(friction >= 0) || viscosity + friction <= 0)
    throw std::invalid_argument("viscosity and friction must be >= 0 and not both zero");
}

}  // namespace activesurf
