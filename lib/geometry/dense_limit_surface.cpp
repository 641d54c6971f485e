#include "geometry/dense_limit_surface.hpp"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <vector>

#include "geometry/limit_positions.hpp"
#include "mesh/loop_subdivision.hpp"

namespace activesurf {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

}  // namespace

double DenseLimitSurface::edge_of(const TriangleMesh& mesh, const Positions& X, EdgeMeasure measure) {
  double sum = 0, longest = 0;
  for (const Edge& e : mesh.edges()) {
    const double h = (X.col(e.v0) - X.col(e.v1)).norm();
    sum += h;
    longest = std::max(longest, h);
  }
  return measure == EdgeMeasure::longest ? longest : sum / static_cast<double>(mesh.edges().size());
}

struct DenseLimitSurface::Tree {
  using AABB = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<SurfaceMesh>>>;
  SurfaceMesh surface;  // the tree refers to it: built after it, never moved
  AABB tree;
};

DenseLimitSurface::DenseLimitSurface(const TriangleMesh& mesh, const Positions& X, double edge, EdgeMeasure measure)
    : sample_{mesh, X}, tree_(std::make_unique<Tree>()) {
  for (; edge_of(sample_.mesh, sample_.positions, measure) > edge && subdivisions_ < 6; ++subdivisions_)
    sample_ = loop_subdivide(sample_);
  sample_.positions = limit_positions(sample_.mesh, sample_.positions);
  std::vector<SurfaceMesh::Vertex_index> v;
  v.reserve(sample_.positions.cols());
  for (Eigen::Index a = 0; a < sample_.positions.cols(); ++a)
    v.push_back(tree_->surface.add_vertex(Point(sample_.positions(0, a), sample_.positions(1, a), sample_.positions(2, a))));
  for (const Triangle& t : sample_.mesh.triangles()) tree_->surface.add_face(v[t[0]], v[t[1]], v[t[2]]);
  tree_->tree.insert(faces(tree_->surface).first, faces(tree_->surface).second, tree_->surface);
  tree_->tree.accelerate_distance_queries();
}

DenseLimitSurface::~DenseLimitSurface() = default;

Eigen::Vector3d DenseLimitSurface::closest_point(const Eigen::Vector3d& x) const {
  const Point p = tree_->tree.closest_point(Point(x.x(), x.y(), x.z()));
  return {p.x(), p.y(), p.z()};
}

}  // namespace activesurf
