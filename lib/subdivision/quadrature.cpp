#include <array>
#include "subdivision/quadrature.hpp"

#include <cmath>
#include <stdexcept>

namespace activesurf {
namespace {

// Orbits of the symmetry group of the triangle, in barycentric coordinates (b0, b1, b2) with
// s = (b1, b2).
void add_centroid(QuadratureRule& r, double w) {
  r.points.emplace_back(1.0 / 3.0, 1.0 / 3.0);
  r.weights.push_back(w);
}
void add_orbit3(QuadratureRule& r, double a, double w) {  // (a, a, 1-2a) and permutations
  const double b = 1.0 - 2.0 * a;
  r.points.emplace_back(a, a);
  r.points.emplace_back(b, a);
  r.points.emplace_back(a, b);
  for (int k = 0; k < 3; ++k) r.weights.push_back(w);
}
void add_orbit6(QuadratureRule& r, double a, double b, double w) {  // (a, b, 1-a-b), all perms
  const double c = 1.0 - a - b;
  for (auto [x, y] : {std::pair{a, b}, {b, a}, {a, c}, {c, a}, {b, c}, {c, b}}) {
    r.points.emplace_back(x, y);
    r.weights.push_back(w);
  }
}

}  // namespace

QuadratureRule triangle_rule(int num_points) {
  QuadratureRule r;
  switch (num_points) {
    case 1:
      r.degree = 1;
      add_centroid(r, 1.0);
      break;
    case 3:
      r.degree = 2;
      add_orbit3(r, 1.0 / 6.0, 1.0 / 3.0);
      break;
    case 6:  // Strang & Fix / Dunavant degree 4
      r.degree = 4;
      add_orbit3(r, 0.445948490915965, 0.223381589678011);
      add_orbit3(r, 0.091576213509771, 0.109951743655322);
      break;
    case 7: {  // Radon's degree-5 rule, closed form
      r.degree = 5;
      const double s15 = std::sqrt(15.0);
      add_centroid(r, 9.0 / 40.0);
      add_orbit3(r, (6.0 - s15) / 21.0, (155.0 - s15) / 1200.0);
      add_orbit3(r, (6.0 + s15) / 21.0, (155.0 + s15) / 1200.0);
      break;
    }
    case 12:  // Dunavant degree 6
      r.degree = 6;
      add_orbit3(r, 0.249286745170910, 0.116786275726379);
      add_orbit3(r, 0.063089014491502, 0.050844906370207);
      add_orbit6(r, 0.053145049844817, 0.310352451033784, 0.082851075618374);
      break;
    default:
      throw std::invalid_argument("no triangle quadrature rule with " + std::to_string(num_points) +
                                  " points; available: 1, 3, 6, 7, 12");
  }
  return r;
}

QuadratureRule subdivided_rule(const QuadratureRule& rule, int levels) {
  if (levels < 0) throw std::invalid_argument("subdivided_rule: levels must be >= 0");
  QuadratureRule out = rule;
  for (int k = 0; k < levels; ++k) {
    QuadratureRule next;
    next.degree = out.degree;
    // Corners of the four halves: three at the corners, and the inverted middle one.
    using V = Eigen::Vector2d;
    const V m01(0.5, 0), m12(0.5, 0.5), m20(0, 0.5);
    const std::array<std::array<V, 3>, 4> sub = {{{V(0, 0), m01, m20}, {m01, V(1, 0), m12}, {m20, m12, V(0, 1)},
                                                   {m12, m20, m01}}};
    for (const auto& t : sub)
      for (int q = 0; q < out.size(); ++q) {
        const V& s = out.points[q];
        next.points.push_back(t[0] + s[0] * (t[1] - t[0]) + s[1] * (t[2] - t[0]));
        next.weights.push_back(0.25 * out.weights[q]);
      }
    out = std::move(next);
  }
  return out;
}

}  // namespace activesurf
