#pragma once
// The search structures shared by the contact searches (between cells, and of a cell's own
// surface): a cell's interaction points, the balls around each element's points, a k-d tree
// over the ball centres, and the exact element-pair criterion.
#include <nanoflann.hpp>
#include <vector>

#include "geometry/surface_integrals.hpp"
#include "geometry/surface_point.hpp"

namespace activesurf::contact_detail {

struct PointCloud {
  std::vector<Eigen::Vector3d> x;
  std::vector<int> element;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  std::size_t kdtree_get_point_count() const { return x.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return x[i][static_cast<Eigen::Index>(d)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

inline PointCloud cloud_of(const BasisTable& table, const Positions& X) {
  PointCloud p;
  for_each_surface_point(table, X, [&](int e, int, const SurfacePoint& sp, double) {
    p.x.push_back(sp.x);
    p.element.push_back(e);
    p.lo = p.lo.cwiseMin(sp.x);
    p.hi = p.hi.cwiseMax(sp.x);
  });
  return p;
}

// Per element: the centre of its quadrature points and the radius of the ball around it
// that holds them all; the centres are the k-d tree's points.
struct ElementBalls {
  std::vector<Eigen::Vector3d> x;  // centres
  std::vector<double> radius;
  double max_radius = 0;
  std::vector<int> first_point;  // points of element e: first_point[e] .. first_point[e + 1]
  std::size_t kdtree_get_point_count() const { return x.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return x[i][static_cast<Eigen::Index>(d)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

inline ElementBalls balls_of(const PointCloud& p) {
  // for_each_surface_point visits elements in order, points of one element together.
  ElementBalls b;
  for (std::size_t i = 0; i < p.x.size(); ++i)
    if (i == 0 || p.element[i] != p.element[i - 1]) b.first_point.push_back(static_cast<int>(i));
  b.first_point.push_back(static_cast<int>(p.x.size()));
  for (std::size_t e = 0; e + 1 < b.first_point.size(); ++e) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int i = b.first_point[e]; i < b.first_point[e + 1]; ++i) c += p.x[i];
    c /= b.first_point[e + 1] - b.first_point[e];
    double r = 0;
    for (int i = b.first_point[e]; i < b.first_point[e + 1]; ++i) r = std::max(r, (p.x[i] - c).norm());
    b.x.push_back(c);
    b.radius.push_back(r);
    b.max_radius = std::max(b.max_radius, r);
  }
  return b;
}

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, ElementBalls>, ElementBalls, 3>;

// Whether some point of element a (cloud A) and some point of element b (cloud B) are
// within radius: the exact criterion, decided at the first such pair.
inline bool elements_within(const PointCloud& A, const ElementBalls& bA, int a, const PointCloud& B, const ElementBalls& bB,
                     int b, double radius) {
  for (int i = bA.first_point[a]; i < bA.first_point[a + 1]; ++i)
    for (int j = bB.first_point[b]; j < bB.first_point[b + 1]; ++j)
      if ((A.x[i] - B.x[j]).squaredNorm() <= radius * radius) return true;
  return false;
}

}  // namespace activesurf::contact_detail
