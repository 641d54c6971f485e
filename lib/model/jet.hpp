#pragma once
#include <Eigen/Dense>
#include <cmath>
#include <type_traits>

namespace activesurf {

// Forward-mode automatic differentiation in N variables: a value with its exact gradient
// and, when Second, its exact Hessian. Model terms write their pointwise densities once,
// templated on the scalar; evaluated on a Jet they yield the exact derivatives the element
// residuals (first order) and Jacobians (second order) need — no finite differences
// anywhere in production code.
template <int N, bool Second>
struct Jet {
  using Vector = Eigen::Matrix<double, N, 1>;
  using Matrix = std::conditional_t<Second, Eigen::Matrix<double, N, N>, Eigen::Matrix<double, 1, 1>>;
  static constexpr bool second = Second;
  double v;
  Vector g;
  Matrix h;

  // Uninitialised on purpose: every operation below assigns all members, and the densities'
  // unused point variables would otherwise cost a zeroed Hessian each.
  Jet() {}  // NOLINT
  Jet(double value) : v(value), g(Vector::Zero()), h(Matrix::Zero()) {}  // NOLINT: constants mix freely
  static Jet variable(double value, int index) {
    Jet t(value);
    t.g[index] = 1.0;
    return t;
  }
};
template <int N>
using Taylor1 = Jet<N, false>;
template <int N>
using Taylor2 = Jet<N, true>;

// Chain rule for a scalar function with derivatives f1 = f'(a.v), f2 = f''(a.v).
template <int N, bool S>
Jet<N, S> apply(const Jet<N, S>& a, double f0, double f1, double f2) {
  Jet<N, S> r;
  r.v = f0;
  r.g = f1 * a.g;
  if constexpr (S) r.h = f1 * a.h + f2 * a.g * a.g.transpose();
  return r;
}

template <int N, bool S>
Jet<N, S> operator+(const Jet<N, S>& a, const Jet<N, S>& b) {
  Jet<N, S> r;
  r.v = a.v + b.v;
  r.g = a.g + b.g;
  if constexpr (S) r.h = a.h + b.h;
  return r;
}
template <int N, bool S>
Jet<N, S> operator-(const Jet<N, S>& a, const Jet<N, S>& b) {
  Jet<N, S> r;
  r.v = a.v - b.v;
  r.g = a.g - b.g;
  if constexpr (S) r.h = a.h - b.h;
  return r;
}
template <int N, bool S>
Jet<N, S> operator-(const Jet<N, S>& a) {
  Jet<N, S> r;
  r.v = -a.v;
  r.g = -a.g;
  if constexpr (S) r.h = -a.h;
  return r;
}
template <int N, bool S>
Jet<N, S> operator*(const Jet<N, S>& a, const Jet<N, S>& b) {
  Jet<N, S> r;
  r.v = a.v * b.v;
  r.g = a.v * b.g + b.v * a.g;
  if constexpr (S) r.h = a.v * b.h + b.v * a.h + a.g * b.g.transpose() + b.g * a.g.transpose();
  return r;
}
template <int N, bool S>
Jet<N, S> operator*(double s, const Jet<N, S>& a) {
  Jet<N, S> r;
  r.v = s * a.v;
  r.g = s * a.g;
  if constexpr (S) r.h = s * a.h;
  return r;
}
template <int N, bool S>
Jet<N, S> operator*(const Jet<N, S>& a, double s) { return s * a; }
template <int N, bool S>
Jet<N, S> inverse(const Jet<N, S>& a) {
  const double i = 1.0 / a.v;
  return apply(a, i, -i * i, 2 * i * i * i);
}
template <int N, bool S>
Jet<N, S> operator/(const Jet<N, S>& a, const Jet<N, S>& b) { return a * inverse(b); }
template <int N, bool S>
Jet<N, S> operator/(const Jet<N, S>& a, double s) { return (1.0 / s) * a; }
template <int N, bool S>
Jet<N, S> sqrt(const Jet<N, S>& a) {
  const double s = std::sqrt(a.v);
  return apply(a, s, 0.5 / s, -0.25 / (s * a.v));
}

// Mixed operations with plain numbers (template deduction does not convert them).
template <int N, bool S>
Jet<N, S> operator+(const Jet<N, S>& a, double s) {
  Jet<N, S> r = a;
  r.v += s;
  return r;
}
template <int N, bool S>
Jet<N, S> operator+(double s, const Jet<N, S>& a) { return a + s; }
template <int N, bool S>
Jet<N, S> operator-(const Jet<N, S>& a, double s) { return a + (-s); }
template <int N, bool S>
Jet<N, S> operator-(double s, const Jet<N, S>& a) { return (-a) + s; }

}  // namespace activesurf
