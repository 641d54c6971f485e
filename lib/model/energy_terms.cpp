#include <stdexcept>

#include "model/bending_term.hpp"
#include "model/tension_term.hpp"

namespace activesurf {

TensionTerm::TensionTerm(const BasisTable& table, double uniform_gamma)
    : points_(table.num_points()),
      gamma_(static_cast<std::size_t>(table.num_elements()) * table.num_points(), uniform_gamma) {}

TensionTerm::TensionTerm(const BasisTable& table, std::vector<double> gamma_at_points)
    : points_(table.num_points()), gamma_(std::move(gamma_at_points)) {
  if (gamma_.size() != static_cast<std::size_t>(table.num_elements()) * table.num_points())
    throw std::invalid_argument("TensionTerm: one tension value per quadrature point is required");
}

BendingTerm::BendingTerm(double kappa, double spontaneous_curvature) : kappa_(kappa), c0_(spontaneous_curvature) {
  if (!(kappa >= 0)) throw std::invalid_argument("bending modulus kappa must be >= 0");
}

}  // namespace activesurf
