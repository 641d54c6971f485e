// Verification: the limit surface of a fitted icosphere converges to the sphere. The test
// measures the observed orders between successive levels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "studies/sphere_convergence.hpp"

using namespace activesurf;

namespace {
struct Study {
  std::vector<double> h, area, volume, total_h, h_l2, h_max;
};
Study run(double R, int points, int max_level) {
  Study s;
  for (int level = 1; level <= max_level; ++level) {
    const auto r = fitted_sphere_errors(level, R, triangle_rule(points));
    s.h.push_back(r.h), s.area.push_back(r.area_error), s.volume.push_back(r.volume_error),
        s.total_h.push_back(r.total_curvature_error), s.h_l2.push_back(r.curvature_l2_error),
        s.h_max.push_back(r.curvature_max_error);
    std::printf("level %d  h/R %.4e  area %.3e  volume %.3e  intH %.3e  H_L2 %.3e  H_max %.3e\n", level,
                r.h / R, r.area_error, r.volume_error, r.total_curvature_error, r.curvature_l2_error,
                r.curvature_max_error);
  }
  return s;
}
double min_order(const std::vector<double>& h, const std::vector<double>& e, const char* name) {
  const auto p = observed_orders(h, e);
  for (double o : p) std::printf("%s order %.2f\n", name, o);
  // Levels 1-3 are pre-asymptotic (the 12 extraordinary neighbourhoods cover most of the
  // sphere); the asymptotic rate is read from levels 3-4-5.
  return std::min(p[p.size() - 1], p[p.size() - 2]);
}
}  // namespace

TEST(FittedSphere, AreaVolumeAndTotalMeanCurvatureConvergeAtLeastQuadratically) {
  const Study s = run(1.3, 6, 5);
  EXPECT_GE(min_order(s.h, s.area, "area"), 2.0);
  EXPECT_GE(min_order(s.h, s.volume, "volume"), 2.0);
  EXPECT_GE(min_order(s.h, s.total_h, "int H dS"), 2.0);
  EXPECT_LT(s.area.back(), 1e-5);
  EXPECT_LT(s.volume.back(), 1e-5);
}

TEST(FittedSphere, PointwiseMeanCurvatureConvergesInL2AndStaysBoundedAtExtraordinaryVertices) {
  // Loop surfaces cannot reproduce a quadratic at a valence-5 vertex (lambda^2 is not an
  // eigenvalue of the subdivision matrix), so H has an O(1)-in-h, mesh-independent error
  // on the few elements around each of the 12 extraordinary vertices: the L2 error then
  // converges only at first order (their area is O(h^2)) and the max error stays bounded.
  const Study s = run(1.3, 6, 5);
  EXPECT_GE(min_order(s.h, s.h_l2, "H L2"), 1.0);
  for (double m : s.h_max) EXPECT_LT(m, 0.03);
}
