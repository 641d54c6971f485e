#pragma once
#include <Eigen/Dense>
#include <memory>

#include "geometry/surface_point.hpp"
#include "mesh/icosphere.hpp"

namespace activesurf {

// A cell's limit surface sampled densely, for closest-point queries: the control mesh is
// Loop-subdivided until its mean or longest edge (`measure`) is at most `edge` (at most six
// times), and the limit points of the subdivided net, which lie exactly on the limit surface,
// are joined by its triangles. The triangles are chords of the surface: a closest point lies inside a convex
// surface by about h^2 kappa / 8 (h the sample's edge, kappa the curvature).
class DenseLimitSurface {
 public:
  enum class EdgeMeasure { mean, longest };
  DenseLimitSurface(const TriangleMesh& mesh, const Positions& X, double edge, EdgeMeasure measure);
  // The mean or longest edge length of a net.
  static double edge_of(const TriangleMesh& mesh, const Positions& X, EdgeMeasure measure);
  ~DenseLimitSurface();
  DenseLimitSurface(const DenseLimitSurface&) = delete;
  DenseLimitSurface& operator=(const DenseLimitSurface&) = delete;

  Eigen::Vector3d closest_point(const Eigen::Vector3d& x) const;
  // The sample: its triangles and points (limit points of the subdivided net).
  const ControlMesh& sample() const { return sample_; }
  int subdivisions() const { return subdivisions_; }

 private:
  ControlMesh sample_;
  int subdivisions_ = 0;
  struct Tree;  // CGAL's AABB tree over the sample's triangles
  std::unique_ptr<Tree> tree_;
};

}  // namespace activesurf
