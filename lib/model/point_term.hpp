#pragma once
#include "model/point_sums.hpp"
#include "model/point_variables.hpp"

namespace activesurf {

// A model term as the cell operator sees it: at quadrature point q of element e with point
// variables z and weight w (the rule weight / 2, per unit parametric area), it adds its residual
// and Jacobian contributions (point_sums.hpp) and gives its density. The list of a cell's terms
// is kept in one place (assembly/cell_operator.hpp), so every integrator sees the same ones.
class PointTerm {
 public:
  virtual ~PointTerm() = default;
  virtual void add_point(const PointVariables<double>& z, int e, int q, double w, PointSums& out) const = 0;
  // The density f(z) (energy per parametric area, or dissipation potential for dissipations).
  virtual double point_value(const PointVariables<double>& z, int e, int q) const = 0;
};

}  // namespace activesurf
