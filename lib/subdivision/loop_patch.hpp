#pragma once
#include <Eigen/Dense>
#include <array>
#include <vector>

#include "mesh/loop_weights.hpp"
#include "mesh/triangle_mesh.hpp"

namespace activesurf {

// Shape data of all control vertices of one element at one point, columns as in
// box_spline.hpp: (B, B_1, B_2, B_11, B_12, B_22).
using PatchShape = Eigen::Matrix<double, 6, Eigen::Dynamic>;

// The Loop-subdivision patch of one element: the element's control vertices <e> (the
// vertices of every triangle touching one of its corners) and an exact evaluator of their
// basis functions at any point of the element.
//
// Exactness at extraordinary vertices: the patch is subdivided locally with Loop's rules
// (Loop's beta weights) until the point falls into a sub-triangle whose corners are all
// regular; there the limit surface is exactly the quartic box spline of that sub-patch.
// Subdivision stencils are carried in terms of the original control vertices, so the
// result is the exact basis of <e> (up to round-off); the number of levels is
// ~log2(1 / distance to the extraordinary corner).
class LoopPatch {
 public:
  LoopPatch(const TriangleMesh& mesh, int element);

  // Global control-vertex indices; for a regular element in box-spline order.
  const std::vector<int>& controls() const { return controls_; }
  bool regular() const { return regular_; }

  // Basis functions and derivatives with respect to the element coordinates s = (s1, s2)
  // at s (inside the closed reference triangle, not at an extraordinary corner).
  // forced_levels > 0 subdivides at least that many times even where the closed form
  // applies; tests use it to check the closed form against Loop's refinement rules.
  PatchShape evaluate(const Eigen::Vector2d& s, int forced_levels = 0) const;

 private:
  std::vector<int> controls_;
  std::vector<Triangle> triangles_;  // local triangles (indices into controls_)
  Triangle element_;                 // local indices of the element corners
  bool regular_ = false;
};

// Loop's limit-position mask for a vertex of valence n: the limit point is
// (1 - n chi) X_v + chi * sum of the one-ring, chi = 1 / (n + 3 / (8 beta(n))), with beta
// the vertex-rule weight of mesh/loop_weights.hpp.
double loop_limit_chi(int valence);

}  // namespace activesurf
