#include "subdivision/box_spline.hpp"

#include <array>
#include <vector>

namespace activesurf {
namespace {

// A term c * u^i v^j w^k of a box-spline basis function (times 1/12).
struct Term {
  double c;
  int i, j, k;
};

// Closed-form regular Loop basis (Stam 1998), written in barycentric monomials.
const std::array<std::vector<Term>, 12>& terms() {
  static const std::array<std::vector<Term>, 12> t = {{
      {{1, 4, 0, 0}, {2, 3, 1, 0}},
      {{1, 4, 0, 0}, {2, 3, 0, 1}},
      {{1, 4, 0, 0}, {2, 3, 0, 1}, {6, 3, 1, 0}, {6, 2, 1, 1}, {12, 2, 2, 0}, {6, 1, 2, 1},
       {6, 1, 3, 0}, {2, 0, 3, 1}, {1, 0, 4, 0}},
      {{6, 4, 0, 0}, {24, 3, 0, 1}, {24, 2, 0, 2}, {8, 1, 0, 3}, {1, 0, 0, 4}, {24, 3, 1, 0},
       {60, 2, 1, 1}, {36, 1, 1, 2}, {6, 0, 1, 3}, {24, 2, 2, 0}, {36, 1, 2, 1}, {12, 0, 2, 2},
       {8, 1, 3, 0}, {6, 0, 3, 1}, {1, 0, 4, 0}},
      {{1, 4, 0, 0}, {6, 3, 0, 1}, {12, 2, 0, 2}, {6, 1, 0, 3}, {1, 0, 0, 4}, {2, 3, 1, 0},
       {6, 2, 1, 1}, {6, 1, 1, 2}, {2, 0, 1, 3}},
      {{2, 1, 3, 0}, {1, 0, 4, 0}},
      {{1, 4, 0, 0}, {6, 3, 0, 1}, {12, 2, 0, 2}, {6, 1, 0, 3}, {1, 0, 0, 4}, {8, 3, 1, 0},
       {36, 2, 1, 1}, {36, 1, 1, 2}, {8, 0, 1, 3}, {24, 2, 2, 0}, {60, 1, 2, 1}, {24, 0, 2, 2},
       {24, 1, 3, 0}, {24, 0, 3, 1}, {6, 0, 4, 0}},
      {{1, 4, 0, 0}, {8, 3, 0, 1}, {24, 2, 0, 2}, {24, 1, 0, 3}, {6, 0, 0, 4}, {6, 3, 1, 0},
       {36, 2, 1, 1}, {60, 1, 1, 2}, {24, 0, 1, 3}, {12, 2, 2, 0}, {36, 1, 2, 1}, {24, 0, 2, 2},
       {6, 1, 3, 0}, {8, 0, 3, 1}, {1, 0, 4, 0}},
      {{2, 1, 0, 3}, {1, 0, 0, 4}},
      {{2, 0, 3, 1}, {1, 0, 4, 0}},
      {{2, 1, 0, 3}, {1, 0, 0, 4}, {6, 1, 1, 2}, {6, 0, 1, 3}, {6, 1, 2, 1}, {12, 0, 2, 2},
       {2, 1, 3, 0}, {6, 0, 3, 1}, {1, 0, 4, 0}},
      {{1, 0, 0, 4}, {2, 0, 1, 3}},
  }};
  return t;
}

// p^n and its first two derivatives (d/dp p^n, d2/dp2 p^n).
struct Powers {
  std::array<double, 5> p0{}, p1{}, p2{};
  explicit Powers(double x) {
    for (int n = 0; n <= 4; ++n) {
      double pn = 1;
      for (int m = 0; m < n; ++m) pn *= x;
      p0[n] = pn;
      p1[n] = n >= 1 ? n * p0[n - 1] : 0.0;
      p2[n] = n >= 2 ? n * (n - 1) * p0[n - 2] : 0.0;
    }
  }
};

}  // namespace

RegularShape box_spline_shape(const Eigen::Vector2d& s) {
  const Powers u(1.0 - s[0] - s[1]), v(s[0]), w(s[1]);
  RegularShape shape = RegularShape::Zero();
  for (int a = 0; a < 12; ++a) {
    for (const Term& t : terms()[a]) {
      // f = u^i v^j w^k with u = 1 - s1 - s2, v = s1, w = s2: chain rule du/ds = (-1, -1).
      const double U = u.p0[t.i], V = v.p0[t.j], W = w.p0[t.k];
      const double Uu = u.p1[t.i], Vv = v.p1[t.j], Ww = w.p1[t.k];
      const double Uuu = u.p2[t.i], Vvv = v.p2[t.j], Www = w.p2[t.k];
      const double c = t.c / 12.0;
      shape(kValue, a) += c * U * V * W;
      shape(kD1, a) += c * (-Uu * V * W + U * Vv * W);
      shape(kD2, a) += c * (-Uu * V * W + U * V * Ww);
      shape(kD11, a) += c * (Uuu * V * W - 2 * Uu * Vv * W + U * Vvv * W);
      shape(kD12, a) += c * (Uuu * V * W - Uu * Vv * W - Uu * V * Ww + U * Vv * Ww);
      shape(kD22, a) += c * (Uuu * V * W - 2 * Uu * V * Ww + U * V * Www);
    }
  }
  return shape;
}

}  // namespace activesurf
