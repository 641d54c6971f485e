#pragma once
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace activesurf {

// A symmetric quadrature rule on the reference triangle {(s1, s2): s1, s2 >= 0, s1 + s2 <= 1}.
// Weights sum to 1, so  int_T f ds1 ds2  ~=  (1/2) sum_q w_q f(s_q).
struct QuadratureRule {
  int degree = 0;  // polynomials up to this total degree are integrated exactly
  std::vector<Eigen::Vector2d> points;
  std::vector<double> weights;
  int size() const { return static_cast<int>(points.size()); }
};

// Available: 1 (degree 1), 3 (degree 2), 6 (degree 4), 7 (degree 5), 12 (degree 6) points.
// Throws std::invalid_argument naming the supported sizes for any other request.
QuadratureRule triangle_rule(int num_points);

// The composite rule: the reference triangle split `levels` times into four (4^levels
// congruent sub-triangles), `rule` on each. Same degree, points 4^levels times denser: for
// integrands that vary on scales below the element size (the adhesion potential).
QuadratureRule subdivided_rule(const QuadratureRule& rule, int levels);

}  // namespace activesurf
