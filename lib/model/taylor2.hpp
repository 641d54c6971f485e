#pragma once
#include <Eigen/Dense>
#include <cmath>

namespace activesurf {

// Second-order forward-mode automatic differentiation in N variables: a value with its exact
// gradient and Hessian. Model terms write their pointwise densities once, templated on the
// scalar; evaluated on Taylor2 they yield the exact derivatives the element residuals and
// Jacobians need (no finite differences anywhere in production code).
template <int N>
struct Taylor2 {
  using Vector = Eigen::Matrix<double, N, 1>;
  using Matrix = Eigen::Matrix<double, N, N>;
  double v = 0;
  Vector g = Vector::Zero();
  Matrix h = Matrix::Zero();

  Taylor2() = default;
  Taylor2(double value) : v(value) {}  // NOLINT: constants mix freely with variables
  static Taylor2 variable(double value, int index) {
    Taylor2 t(value);
    t.g[index] = 1.0;
    return t;
  }
};

// Chain rule for a scalar function with derivatives f1 = f'(a.v), f2 = f''(a.v).
template <int N>
Taylor2<N> apply(const Taylor2<N>& a, double f0, double f1, double f2) {
  Taylor2<N> r;
  r.v = f0;
  r.g = f1 * a.g;
  r.h = f1 * a.h + f2 * a.g * a.g.transpose();
  return r;
}

template <int N>
Taylor2<N> operator+(const Taylor2<N>& a, const Taylor2<N>& b) {
  Taylor2<N> r;
  r.v = a.v + b.v;
  r.g = a.g + b.g;
  r.h = a.h + b.h;
  return r;
}
template <int N>
Taylor2<N> operator-(const Taylor2<N>& a, const Taylor2<N>& b) {
  Taylor2<N> r;
  r.v = a.v - b.v;
  r.g = a.g - b.g;
  r.h = a.h - b.h;
  return r;
}
template <int N>
Taylor2<N> operator-(const Taylor2<N>& a) {
  Taylor2<N> r;
  r.v = -a.v;
  r.g = -a.g;
  r.h = -a.h;
  return r;
}
template <int N>
Taylor2<N> operator*(const Taylor2<N>& a, const Taylor2<N>& b) {
  Taylor2<N> r;
  r.v = a.v * b.v;
  r.g = a.v * b.g + b.v * a.g;
  r.h = a.v * b.h + b.v * a.h + a.g * b.g.transpose() + b.g * a.g.transpose();
  return r;
}
template <int N>
Taylor2<N> operator*(double s, const Taylor2<N>& a) {
  Taylor2<N> r;
  r.v = s * a.v;
  r.g = s * a.g;
  r.h = s * a.h;
  return r;
}
template <int N>
Taylor2<N> operator*(const Taylor2<N>& a, double s) { return s * a; }
template <int N>
Taylor2<N> inverse(const Taylor2<N>& a) {
  const double i = 1.0 / a.v;
  return apply(a, i, -i * i, 2 * i * i * i);
}
template <int N>
Taylor2<N> operator/(const Taylor2<N>& a, const Taylor2<N>& b) { return a * inverse(b); }
template <int N>
Taylor2<N> operator/(const Taylor2<N>& a, double s) { return (1.0 / s) * a; }
template <int N>
Taylor2<N> sqrt(const Taylor2<N>& a) {
  const double s = std::sqrt(a.v);
  return apply(a, s, 0.5 / s, -0.25 / (s * a.v));
}

// Mixed operations with plain numbers (template deduction does not convert them).
template <int N>
Taylor2<N> operator+(const Taylor2<N>& a, double s) {
  Taylor2<N> r = a;
  r.v += s;
  return r;
}
template <int N>
Taylor2<N> operator+(double s, const Taylor2<N>& a) { return a + s; }
template <int N>
Taylor2<N> operator-(const Taylor2<N>& a, double s) { return a + (-s); }
template <int N>
Taylor2<N> operator-(double s, const Taylor2<N>& a) { return (-a) + s; }

}  // namespace activesurf
