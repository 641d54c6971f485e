#pragma once
// A model term of this program's own: the pressure p of the medium around the cell. Its energy
// is E = p V with V = (1/3) int x . n dS the enclosed volume, so it pushes every surface point
// inward with the traction -p n. Against the cell's own pressure P (the multiplier of its
// volume constraint), only P - p enters the force balance: with the term, a cell follows
// exactly the flow it follows without it, and its pressure is higher by p. That is what the
// test of this example checks, besides the Jacobian against finite differences.
//
// Written in invariants (model/invariant_chain.hpp): the density per parametric area is
// p x . (e_1 x e_2) / 3, a function of one triple product of the point variables x, e_1, e_2.
// The library derives the residual and the exact Jacobian from it.
#include <cmath>
#include <memory>

#include "model/invariant_chain.hpp"
#include "simulation/term_registry.hpp"

class ExternalPressure : public activesurf::InvariantTerm<ExternalPressure, activesurf::TermRole::energy> {
 public:
  explicit ExternalPressure(double pressure) : pressure_(pressure) {}

  // The point variables the density reads: slot 0 x, 1 e_1, 2 e_2 (model/point_variables.hpp).
  static constexpr std::array<int, 3> active_slots = {0, 1, 2};
  static constexpr std::array<activesurf::Invariant, 1> invariants = {activesurf::triple_of(0, 1, 2)};

  // T is double or an automatic-differentiation type: write it once, with T arithmetic.
  template <typename T>
  T of_invariants(const std::array<T, 1>& u, int /*element*/, int /*point*/) const {
    return pressure_ * u[0] / 3.0;
  }

 private:
  double pressure_;
};

// Registers the type `external_pressure` with its one key, `pressure` (the medium's
// pressure, in the units of the cell's: gamma_bar / l). Any finite value is allowed; a
// negative one pulls the surface outward.
inline void register_external_pressure() {
  activesurf::register_term("external_pressure", [](activesurf::ConfigSection& c) -> activesurf::ExtraTerm::Maker {
    const double p = c.require<double>("pressure");
    if (!std::isfinite(p)) c.fail("pressure", "must be a finite number");
    // The term holds no data per quadrature point, so it ignores the cell's table.
    return [p](const activesurf::BasisTable&) { return std::make_shared<const ExternalPressure>(p); };
  });
}
