#pragma once
#include <Eigen/Dense>
#include <array>

#include "geometry/surface_point.hpp"
#include "model/point_variables.hpp"

namespace activesurf {

// Value, gradient and Hessian of  sum_q (w_q / 2) f(z_q)  over one element with respect to
// its element dofs: the 3K control positions (x, y, z of each control in table order), then,
// for velocity-dependent densities, the 3K control velocities.
struct ElementDerivatives {
  double value = 0;
  Eigen::VectorXd gradient;
  Eigen::MatrixXd hessian;
};

// A model term declares the point-variable slots its density reads (point_variables.hpp),
// e.g. {1, 2} for a density of e_1 and e_2 only; automatic differentiation then runs in
// 3 * (number of slots) variables instead of all of them, which is where the cost is.
// Slots >= 6 make the term velocity dependent (a dissipation potential).
template <typename Term>
constexpr bool velocity_dependent() {
  for (int s : Term::active_slots)
    if (s >= 6) return true;
  return false;
}

namespace detail {

template <typename T, std::size_t S>
PointVariables<T, 9> point_variables(const ShapeView& shape, std::span<const int> controls,
                                     const std::array<int, S>& slots, const Positions& X, const Positions* V,
                                     bool seed) {
  PointVariables<T, 9> z;
  for (std::size_t i = 0; i < S; ++i) {
    const int s = slots[i];
    const Positions& P = s < 6 ? X : *V;
    Eigen::Vector3d val = Eigen::Vector3d::Zero();
    for (std::size_t a = 0; a < controls.size(); ++a)
      val += shape(shape_row_of_slot(s), static_cast<Eigen::Index>(a)) * P.col(controls[a]);
    for (int k = 0; k < 3; ++k) {
      if constexpr (std::is_same_v<T, double>) {
        z.slot[s][k] = val[k];
      } else {
        z.slot[s][k] = seed ? T::variable(val[k], static_cast<int>(3 * i) + k) : T(val[k]);
      }
    }
  }
  return z;
}

}  // namespace detail

// Element value of a term's density (pass the velocities V for velocity-dependent terms).
template <typename Term>
double element_value_impl(const Term& term, const BasisTable& table, int e, const Positions& X,
                          const Positions* V) {
  const auto controls = table.controls(e);
  double value = 0;
  for (int q = 0; q < table.num_points(); ++q) {
    const auto z = detail::point_variables<double>(table.shape_matrix(e, q), controls, Term::active_slots, X, V, false);
    value += 0.5 * table.rule().weights[q] * term.density(z, e, q);
  }
  return value;
}

// Element value, gradient and (when Hessian) Hessian of a term, with respect to positions
// and, for velocity-dependent terms, velocities. With Hessian = false only the value and
// gradient are computed (residual evaluations).
template <bool Hessian, typename Term>
ElementDerivatives element_derivatives_impl(const Term& term, const BasisTable& table, int e, const Positions& X,
                                            const Positions* V) {
  constexpr auto slots = Term::active_slots;
  constexpr int S = static_cast<int>(slots.size());
  using T = Jet<3 * S, Hessian>;
  const auto controls = table.controls(e);
  const int K = static_cast<int>(controls.size());
  const int groups = velocity_dependent<Term>() ? 2 : 1;
  ElementDerivatives out;
  out.gradient = Eigen::VectorXd::Zero(3 * K * groups);
  if constexpr (Hessian) out.hessian = Eigen::MatrixXd::Zero(3 * K * groups, 3 * K * groups);
  auto dof = [K](int slot, int a) { return (slot < 6 ? 0 : 3 * K) + 3 * a; };

  // Hessian in Kronecker form: H[(a,k),(b,l)] = sum_ij B_i(a) h[(i,k),(j,l)] B_j(b), with B_i
  // the shape row of slot i. Per group pair (positions, velocities) and component pair
  // (k, l) it is the K x K product B_g^T h_kl B_g', accumulated over points, scattered once.
  // For velocity-dependent terms the (positions, positions) block is not formed: the DAE
  // Jacobian needs only d2R/dV2 = M and d2R/dVdX (docs/design.md §2); it stays zero.
  constexpr int G = velocity_dependent<Term>() ? 2 : 1;
  constexpr auto group_slots = [] {
    std::array<std::array<int, S>, 2> idx{};
    std::array<int, 2> count{};
    for (int i = 0; i < S; ++i) {
      const int g = Term::active_slots[i] < 6 ? 0 : 1;
      idx[g][count[g]++] = i;
    }
    return std::pair{idx, count};
  }();
  const auto& [gidx, gcount] = group_slots;
  std::array<std::array<Eigen::MatrixXd, 9>, 4> blocks;
  std::array<Eigen::MatrixXd, 2> Bg;
  for (int g = 0; g < G; ++g) Bg[g].resize(gcount[g], K);
  auto needed = [&](int gi, int gj) { return G == 1 || !(gi == 0 && gj == 0); };
  if constexpr (Hessian)
    for (int gi = 0; gi < G; ++gi)
      for (int gj = 0; gj < G; ++gj)
        if (needed(gi, gj))
          for (auto& m : blocks[2 * gi + gj]) m = Eigen::MatrixXd::Zero(K, K);

  for (int q = 0; q < table.num_points(); ++q) {
    const auto shape = table.shape_matrix(e, q);
    const double w = 0.5 * table.rule().weights[q];
    const auto z = detail::point_variables<T>(shape, controls, slots, X, V, true);
    const T f = term.density(z, e, q);
    out.value += w * f.v;
    // z_{3i+k} = sum_a B_i(a) * dof(slot i, a)_k: the chain rule is a sum over slots.
    for (int i = 0; i < S; ++i) {
      const Eigen::Vector3d gi = w * f.g.template segment<3>(3 * i);
      const int row = shape_row_of_slot(slots[i]);
      for (int a = 0; a < K; ++a) out.gradient.template segment<3>(dof(slots[i], a)) += shape(row, a) * gi;
    }
    if constexpr (Hessian) {
      for (int g = 0; g < G; ++g)
        for (int m = 0; m < gcount[g]; ++m) Bg[g].row(m) = shape.row(shape_row_of_slot(slots[gidx[g][m]]));
      for (int gi = 0; gi < G; ++gi)
        for (int gj = 0; gj < G; ++gj) {
          if (!needed(gi, gj)) continue;
          Eigen::MatrixXd hkl(gcount[gi], gcount[gj]);
          for (int k = 0; k < 3; ++k)
            for (int l = 0; l < 3; ++l) {
              for (int m = 0; m < gcount[gi]; ++m)
                for (int n = 0; n < gcount[gj]; ++n) hkl(m, n) = w * f.h(3 * gidx[gi][m] + k, 3 * gidx[gj][n] + l);
              blocks[2 * gi + gj][3 * k + l].noalias() += Bg[gi].transpose() * (hkl * Bg[gj]);
            }
        }
    }
  }
  if constexpr (Hessian)
    for (int gi = 0; gi < G; ++gi)
      for (int gj = 0; gj < G; ++gj) {
        if (!needed(gi, gj)) continue;
        for (int k = 0; k < 3; ++k)
          for (int l = 0; l < 3; ++l) {
            const Eigen::MatrixXd& m = blocks[2 * gi + gj][3 * k + l];
            for (int a = 0; a < K; ++a)
              for (int b = 0; b < K; ++b) out.hessian(3 * K * gi + 3 * a + k, 3 * K * gj + 3 * b + l) = m(a, b);
          }
      }
  return out;
}

template <typename Term>
double element_value(const Term& term, const BasisTable& table, int e, const Positions& X) {
  static_assert(!velocity_dependent<Term>(), "this term needs the velocities");
  return element_value_impl(term, table, e, X, nullptr);
}
template <typename Term>
double element_value(const Term& term, const BasisTable& table, int e, const Positions& X, const Positions& V) {
  return element_value_impl(term, table, e, X, &V);
}
template <bool Hessian, typename Term>
ElementDerivatives element_derivatives(const Term& term, const BasisTable& table, int e, const Positions& X) {
  static_assert(!velocity_dependent<Term>(), "this term needs the velocities");
  return element_derivatives_impl<Hessian>(term, table, e, X, nullptr);
}
template <bool Hessian, typename Term>
ElementDerivatives element_derivatives(const Term& term, const BasisTable& table, int e, const Positions& X,
                                       const Positions& V) {
  return element_derivatives_impl<Hessian>(term, table, e, X, &V);
}

}  // namespace activesurf
