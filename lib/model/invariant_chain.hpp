#pragma once
#include <Eigen/Dense>
#include <array>

#include "model/jet.hpp"
#include "model/point_sums.hpp"
#include "model/point_term.hpp"
#include "model/point_variables.hpp"

namespace activesurf {

// Every density of the model is a function F(u) of a few scalar invariants u of the point
// variables z (point_variables.hpp), each a dot or triple product of slots:
//   dot(a, b)       u = z_a . z_b                (metric g_ij, friction |v|^2, e_i . d_j v)
//   triple(a, b, c) u = z_a . (z_b x z_c)        (curvature times area -m . d_i e_j, volume)
// Their derivatives in z are known in closed form (gradients are vectors of the other
// slots, Hessians are identities and cross-product matrices), so the exact point Hessian is
//   d2F/dz2 = sum_i F_i d2u_i/dz2 + G F'' G^T,    G = [du_1/dz ... du_N/dz],
// with F', F'' from forward AD in the N invariants only (N <= 8) instead of generic
// second-order AD in all 3 x (slots) point variables. The same F written once also gives the
// plain density (density_of_invariants), which the reference path and the tests use.
struct Invariant {
  enum Kind { dot, triple } kind;
  int a, b, c;
};
constexpr Invariant dot_of(int a, int b) { return {Invariant::dot, a, b, -1}; }
constexpr Invariant triple_of(int a, int b, int c) { return {Invariant::triple, a, b, c}; }

template <typename T, std::size_t N>
std::array<T, N> invariants_of(const PointVariables<T>& z, const std::array<Invariant, N>& list) {
  std::array<T, N> u;
  for (std::size_t i = 0; i < N; ++i) {
    const Invariant& v = list[i];
    u[i] = v.kind == Invariant::dot ? dot(z.slot[v.a], z.slot[v.b]) : dot(z.slot[v.a], cross(z.slot[v.b], z.slot[v.c]));
  }
  return u;
}

// How a term's derivatives enter the residual F = dR/dXdot + dE/dX - P dV/dX (docs/design.md §2):
//   energy:      all slots are positions; F += dF/dz, H += alpha d2F/dz2;
//   dissipation: F += dF/dz_v (velocity slots only), H += alpha d2F/dz_v dz_x + beta d2F/dz_v dz_v.
enum class TermRole { energy, dissipation };

// [v]x: the matrix of the cross product, [v]x w = v x w.
inline Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

namespace detail {

inline Eigen::Vector3d vec(const Vec3<double>& v) { return {v[0], v[1], v[2]}; }

// Position of each slot in a term's active-slot list (-1 when absent).
template <std::size_t S>
constexpr std::array<int, 9> slot_positions(const std::array<int, S>& slots) {
  std::array<int, 9> p{-1, -1, -1, -1, -1, -1, -1, -1, -1};
  for (std::size_t i = 0; i < S; ++i) p[slots[i]] = static_cast<int>(i);
  return p;
}

}  // namespace detail

// Adds w F(u(z)) of `term` at one point: its residual part to out.g and, when out.hessian, its
// Jacobian part to out.H (TermRole above). Term provides active_slots, invariants and
// template <typename T> T of_invariants(const std::array<T, N>& u, int e, int q) const.
template <TermRole Role, typename Term>
void add_invariant_chain(const Term& term, const PointVariables<double>& z, int e, int q, double w, PointSums& out) {
  constexpr auto slots = Term::active_slots;
  constexpr auto list = Term::invariants;
  constexpr int S = static_cast<int>(slots.size()), N = static_cast<int>(list.size());
  constexpr auto pos = detail::slot_positions(slots);
  const auto u = invariants_of(z, list);

  // F' and F'' in the invariants.
  Eigen::Matrix<double, N, 1> F1;
  Eigen::Matrix<double, N, N> F2;
  if (out.hessian) {
    std::array<Jet<N, true>, N> uj;
    for (int i = 0; i < N; ++i) uj[i] = Jet<N, true>::variable(u[i], i);
    const Jet<N, true> f = term.of_invariants(uj, e, q);
    F1 = w * f.g;
    F2 = w * f.h;
  } else {
    std::array<Jet<N, false>, N> uj;
    for (int i = 0; i < N; ++i) uj[i] = Jet<N, false>::variable(u[i], i);
    F1 = w * term.of_invariants(uj, e, q).g;
  }

  // G: the gradient of every invariant in the active point variables (3 per slot).
  Eigen::Matrix<double, 3 * S, N> G = Eigen::Matrix<double, 3 * S, N>::Zero();
  for (int i = 0; i < N; ++i) {
    const Invariant& v = list[i];
    const auto za = detail::vec(z.slot[v.a]), zb = detail::vec(z.slot[v.b]);
    if (v.kind == Invariant::dot) {
      G.template block<3, 1>(3 * pos[v.a], i) += zb;
      G.template block<3, 1>(3 * pos[v.b], i) += za;
    } else {
      const auto zc = detail::vec(z.slot[v.c]);
      G.template block<3, 1>(3 * pos[v.a], i) += zb.cross(zc);
      G.template block<3, 1>(3 * pos[v.b], i) += zc.cross(za);
      G.template block<3, 1>(3 * pos[v.c], i) += za.cross(zb);
    }
  }
  auto is_residual_row = [](int slot) { return Role == TermRole::energy || slot >= 6; };
  const Eigen::Matrix<double, 3 * S, 1> grad = G * F1;
  for (int s = 0; s < S; ++s) {
    if (!is_residual_row(slots[s])) continue;
    for (int k = 0; k < 3; ++k) out.g[PointSums::index(k, shape_row_of_slot(slots[s]))] += grad[3 * s + k];
  }
  if (!out.hessian) return;

  Eigen::Matrix<double, 3 * S, 3 * S> H = G * (F2 * G.transpose());
  for (int i = 0; i < N; ++i) {
    const Invariant& v = list[i];
    const double f = F1[i];
    if (v.kind == Invariant::dot) {
      for (int k = 0; k < 3; ++k) {
        H(3 * pos[v.a] + k, 3 * pos[v.b] + k) += f;
        H(3 * pos[v.b] + k, 3 * pos[v.a] + k) += f;
      }
    } else {
      // d2(a . b x c): block (a, b) = -[c]x, (b, c) = -[a]x, (c, a) = -[b]x, and transposes.
      const int A = 3 * pos[v.a], B = 3 * pos[v.b], C = 3 * pos[v.c];
      const Eigen::Matrix3d ca = f * cross_matrix(detail::vec(z.slot[v.a]));
      const Eigen::Matrix3d cb = f * cross_matrix(detail::vec(z.slot[v.b]));
      const Eigen::Matrix3d cc = f * cross_matrix(detail::vec(z.slot[v.c]));
      H.template block<3, 3>(A, B) -= cc;
      H.template block<3, 3>(B, A) += cc;
      H.template block<3, 3>(B, C) -= ca;
      H.template block<3, 3>(C, B) += ca;
      H.template block<3, 3>(C, A) -= cb;
      H.template block<3, 3>(A, C) += cb;
    }
  }
  for (int s = 0; s < S; ++s) {
    if (!is_residual_row(slots[s])) continue;
    const int rs = shape_row_of_slot(slots[s]);
    for (int t = 0; t < S; ++t) {
      if (Role == TermRole::dissipation && slots[t] < 6 && out.alpha == 0) continue;
      const double weight = slots[t] < 6 ? out.alpha : out.beta;
      const int rt = shape_row_of_slot(slots[t]);
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l)
          out.H(PointSums::index(k, rs), PointSums::index(l, rt)) += weight * H(3 * s + k, 3 * t + l);
    }
  }
}

// The shape every term written in invariants shares: Derived provides active_slots,
// invariants and of_invariants; this gives the plain density (the reference path,
// element_integrator.hpp) and the PointTerm interface (the chain rule above).
template <typename Derived, TermRole Role>
class InvariantTerm : public PointTerm {
 public:
  template <typename T>
  T density(const PointVariables<T>& z, int e, int q) const {
    return self().of_invariants(invariants_of(z, Derived::invariants), e, q);
  }
  void add_point(const PointVariables<double>& z, int e, int q, double w, PointSums& out) const override {
    add_invariant_chain<Role>(self(), z, e, q, w, out);
  }
  double point_value(const PointVariables<double>& z, int e, int q) const override { return density(z, e, q); }

 private:
  const Derived& self() const { return static_cast<const Derived&>(*this); }
};

}  // namespace activesurf
