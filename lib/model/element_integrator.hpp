#pragma once
#include <Eigen/Dense>

#include "geometry/surface_point.hpp"
#include "model/point_variables.hpp"

namespace activesurf {

// Value, gradient and Hessian of  sum_q (w_q / 2) f(z_q)  over one element with respect to
// its element dofs: the 3K control positions (x, y, z of each control in table order), then,
// for velocity-dependent densities (Slots = 9), the 3K control velocities.
struct ElementDerivatives {
  double value = 0;
  Eigen::VectorXd gradient;
  Eigen::MatrixXd hessian;
};

// The density is called as density(z, e, q) with z a PointVariables<T, Slots>; it returns
// the integrand per unit parametric area (so it includes |e_1 x e_2| where it integrates
// over the surface).
template <int Slots, typename Density>
double integrate_element_value(const BasisTable& table, int e, const Positions& X,
                               const Positions* V, const Density& density) {
  const auto controls = table.controls(e);
  double value = 0;
  for (int q = 0; q < table.num_points(); ++q) {
    const auto shape = table.shape_matrix(e, q);
    PointVariables<double, Slots> z;
    for (int s = 0; s < Slots; ++s) {
      const Positions& P = s < 6 ? X : *V;
      Eigen::Vector3d val = Eigen::Vector3d::Zero();
      for (std::size_t a = 0; a < controls.size(); ++a)
        val += shape(shape_row_of_slot(s), static_cast<Eigen::Index>(a)) * P.col(controls[a]);
      z.slot[s] = {val[0], val[1], val[2]};
    }
    value += 0.5 * table.rule().weights[q] * density(z, e, q);
  }
  return value;
}

// With Hessian = false only the value and gradient are computed (residual evaluations).
template <int Slots, bool Hessian = true, typename Density>
ElementDerivatives integrate_element(const BasisTable& table, int e, const Positions& X,
                                     const Positions* V, const Density& density) {
  constexpr int N = 3 * Slots;
  using T = Jet<N, Hessian>;
  const auto controls = table.controls(e);
  const int K = static_cast<int>(controls.size());
  const int groups = Slots > 6 ? 2 : 1;
  ElementDerivatives out;
  out.gradient = Eigen::VectorXd::Zero(3 * K * groups);
  if constexpr (Hessian) out.hessian = Eigen::MatrixXd::Zero(3 * K * groups, 3 * K * groups);
  auto dof = [K](int slot, int a) { return (slot < 6 ? 0 : 3 * K) + 3 * a; };

  for (int q = 0; q < table.num_points(); ++q) {
    const auto shape = table.shape_matrix(e, q);
    const double w = 0.5 * table.rule().weights[q];
    PointVariables<T, Slots> z;
    for (int s = 0; s < Slots; ++s) {
      const Positions& P = s < 6 ? X : *V;
      Eigen::Vector3d val = Eigen::Vector3d::Zero();
      for (int a = 0; a < K; ++a) val += shape(shape_row_of_slot(s), a) * P.col(controls[a]);
      for (int k = 0; k < 3; ++k) z.slot[s][k] = T::variable(val[k], 3 * s + k);
    }
    const T f = density(z, e, q);
    out.value += w * f.v;
    // z_{3s+k} = sum_a shape(row(s), a) * dof(s, a)_k: the chain rule is a sum over slots.
    for (int a = 0; a < K; ++a)
      for (int s = 0; s < Slots; ++s)
        out.gradient.segment<3>(dof(s, a)) += w * shape(shape_row_of_slot(s), a) * f.g.template segment<3>(3 * s);
    if constexpr (Hessian) {
      for (int s = 0; s < Slots; ++s)
        for (int t = 0; t < Slots; ++t) {
          const Eigen::Matrix3d block = w * f.h.template block<3, 3>(3 * s, 3 * t);
          if (block.cwiseAbs().maxCoeff() == 0.0) continue;
          for (int a = 0; a < K; ++a) {
            const double sa = shape(shape_row_of_slot(s), a);
            if (sa == 0.0) continue;
            for (int b = 0; b < K; ++b)
              out.hessian.template block<3, 3>(dof(s, a), dof(t, b)) += sa * shape(shape_row_of_slot(t), b) * block;
          }
        }
    }
  }
  return out;
}

// The same for a model term object: energies (densities of the configuration, Slots = 6)
// and dissipation potentials (densities of configuration and velocity, Slots = 9).
template <typename Term>
double energy_value(const Term& term, const BasisTable& table, int e, const Positions& X) {
  return integrate_element_value<6>(table, e, X, nullptr,
                                    [&term](const auto& z, int el, int q) { return term.density(z, el, q); });
}
template <bool Hessian = true, typename Term>
ElementDerivatives energy_derivatives(const Term& term, const BasisTable& table, int e, const Positions& X) {
  return integrate_element<6, Hessian>(table, e, X, nullptr,
                                       [&term](const auto& z, int el, int q) { return term.density(z, el, q); });
}
template <typename Term>
double dissipation_value(const Term& term, const BasisTable& table, int e, const Positions& X, const Positions& V) {
  return integrate_element_value<9>(table, e, X, &V,
                                    [&term](const auto& z, int el, int q) { return term.density(z, el, q); });
}
template <bool Hessian = true, typename Term>
ElementDerivatives dissipation_derivatives(const Term& term, const BasisTable& table, int e, const Positions& X,
                                           const Positions& V) {
  return integrate_element<9, Hessian>(table, e, X, &V,
                                       [&term](const auto& z, int el, int q) { return term.density(z, el, q); });
}

}  // namespace activesurf
