#include "geometry/remesh.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "geometry/dense_limit_surface.hpp"
#include "geometry/sphere_fit.hpp"
#include "geometry/surface_integrals.hpp"
#include "mesh/loop_subdivision.hpp"
#include "subdivision/quadrature.hpp"

namespace activesurf {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

SurfaceMesh to_cgal(const TriangleMesh& mesh, const Eigen::Matrix3Xd& points) {
  SurfaceMesh out;
  std::vector<SurfaceMesh::Vertex_index> v;
  v.reserve(points.cols());
  for (Eigen::Index a = 0; a < points.cols(); ++a) v.push_back(out.add_vertex(Point(points(0, a), points(1, a), points(2, a))));
  for (const Triangle& t : mesh.triangles()) out.add_face(v[t[0]], v[t[1]], v[t[2]]);
  return out;
}

ControlMesh from_cgal(const SurfaceMesh& surface) {  // after collect_garbage: indices 0..n-1
  Eigen::Matrix3Xd points(3, static_cast<Eigen::Index>(surface.number_of_vertices()));
  for (const auto v : surface.vertices()) {
    const Point& p = surface.point(v);
    points.col(static_cast<Eigen::Index>(v.idx())) = Eigen::Vector3d(p.x(), p.y(), p.z());
  }
  std::vector<Triangle> triangles;
  triangles.reserve(surface.number_of_faces());
  for (const auto f : surface.faces()) {
    Triangle t{};
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(surface.halfedge(f), surface)) t[k++] = static_cast<int>(v.idx());
    triangles.push_back(t);
  }
  return {TriangleMesh(static_cast<int>(points.cols()), std::move(triangles)), std::move(points)};
}

// The triangle that traverses the directed edge p->q.
int triangle_with(const TriangleMesh& mesh, int p, int q) {
  for (int t : mesh.vertex_triangles(p)) {
    const Triangle& tr = mesh.triangle(t);
    for (int k = 0; k < 3; ++k)
      if (tr[k] == p && tr[(k + 1) % 3] == q) return t;
  }
  return -1;
}

bool adjacent(const TriangleMesh& mesh, int a, int b) {
  const auto ring = mesh.neighbours(a);
  return std::find(ring.begin(), ring.end(), b) != ring.end();
}

// Flips edge p-q, whose triangles (p, q, r) and (q, p, s) become (r, p, s) and (s, q, r),
// if r and s are not joined already; true if it did.
bool flip(ControlMesh& c, int p, int q) {
  const TriangleMesh& mesh = c.mesh;
  const int r = mesh.third_vertex(p, q), s = mesh.third_vertex(q, p);
  if (r < 0 || s < 0 || adjacent(mesh, r, s)) return false;
  std::vector<Triangle> triangles = mesh.triangles();
  triangles[triangle_with(mesh, p, q)] = {r, p, s};
  triangles[triangle_with(mesh, q, p)] = {s, q, r};
  c.mesh = TriangleMesh(mesh.num_vertices(), std::move(triangles));
  return true;
}

// Brings valences into 5..7 by edge flips, one at a time, and removes 7s where that also
// removes 5s. Other valences are legal for Loop surfaces, but the control points that
// interpolate a smooth surface stand far off it around them (a valence-4 vertex makes control
// triangles of aspect ratio 10 where the rest are below 2.5), and beside a 7 the limit surface
// bulges off a sphere by ~1e-3 of its radius. A vertex of valence below 5 gains one by flipping
// an edge a-b across from it; one above 6 loses one by flipping one of its own edges v-a, if
// the two vertices across it are 5s (for a 7) or at most 6s (for more). Only flips that leave
// every valence in 5..7 are taken. Returns the number of flips.
int even_out_valences(ControlMesh& c) {
  int flips = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int v = 0; v < c.mesh.num_vertices() && !changed; ++v) {
      const TriangleMesh& mesh = c.mesh;
      const int n = mesh.valence(v);
      const auto ring = mesh.neighbours(v);
      for (std::size_t k = 0; k < ring.size() && !changed; ++k) {
        const int a = ring[k], b = ring[(k + 1) % ring.size()];
        auto val = [&](int w) { return mesh.valence(w); };
        if (n < 5) {  // a and b lose one, the vertex across a-b gains one
          const int x = mesh.third_vertex(b, a);
          if (val(a) >= 6 && val(b) >= 6 && x >= 0 && val(x) <= 6) changed = flip(c, a, b);
        } else if (n > 6) {  // v and a lose one, the two vertices across v-a gain one
          const int r = mesh.third_vertex(v, a), s = mesh.third_vertex(a, v);
          const int room = n > 7 ? 6 : 5;  // a 7 only where it removes 5s as well
          if (val(a) >= 6 && r >= 0 && s >= 0 && val(r) <= room && val(s) <= room) changed = flip(c, v, a);
        }
      }
    }
    flips += changed;
  }
  return flips;
}

}  // namespace

double enclosed_volume(const TriangleMesh& mesh, const Positions& X) {
  return measure_surface(BasisTable(mesh, triangle_rule(6)), X).volume;
}

Remeshed remesh_limit_surface(const TriangleMesh& mesh, const Positions& X, double target_edge) {
  if (!(target_edge > 0)) throw std::invalid_argument("remesh: the target edge length must be positive");
  // 1. Dense sample of the old limit surface.
  const DenseLimitSurface fine(mesh, X, 0.25 * target_edge, DenseLimitSurface::EdgeMeasure::longest);
  const SurfaceMesh sample = to_cgal(fine.sample().mesh, fine.sample().positions);
  auto on_old_surface = [&](const Eigen::Vector3d& x) { return fine.closest_point(x); };

  // 2. Isotropic remeshing onto that surface, at twice the target: step 4 halves the edges.
  SurfaceMesh surface = sample;
  namespace PMP = CGAL::Polygon_mesh_processing;
  PMP::isotropic_remeshing(faces(surface), 2 * target_edge, surface, CGAL::parameters::number_of_iterations(10));
  surface.collect_garbage();
  ControlMesh coarse = from_cgal(surface);

  // 3. Valences in 5..7, then the vertices evened out again: each moved to the mean of its
  //    ring and back onto the old surface, a few sweeps (a flip leaves long, thin triangles).
  const int flips = even_out_valences(coarse);
  for (int sweep = 0; sweep < 5; ++sweep) {
    Eigen::Matrix3Xd moved(3, coarse.mesh.num_vertices());
    for (int v = 0; v < coarse.mesh.num_vertices(); ++v) {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (int w : coarse.mesh.neighbours(v)) mean += coarse.positions.col(w);
      moved.col(v) = on_old_surface(mean / coarse.mesh.valence(v));
    }
    coarse.positions = std::move(moved);
  }

  // 4. Control points whose limit points are the remeshed vertices (Loop's limit mask needs
  //    only the one-ring, so it holds at any vertex), then one Loop subdivision step: this
  //    code's Loop patches allow one irregular vertex a triangle, which a remeshed mesh does not
  //    give (neighbouring valences 5 and 7 are common) and its subdivision does. The surface is
  //    that of the coarse control points; subdividing them gives a smooth, well-shaped net.
  ControlMesh refined = loop_subdivide({coarse.mesh, fit_limit_points(coarse.mesh, coarse.positions)});
  Eigen::Matrix3Xd& Y = refined.positions;

  // 5. At the old volume.
  const double scale = scale_to_volume(refined.mesh, Y, enclosed_volume(mesh, X));
  return {std::move(refined), scale, flips, fine.subdivisions()};
}

double scale_to_volume(const TriangleMesh& mesh, Eigen::Matrix3Xd& Y, double volume) {
  // A scale about the centroid moves the surface too, which changes the quadrature's volume
  // at the round-off level (~1e-9): a second pass takes that out.
  const Eigen::Vector3d centre = Y.rowwise().mean();
  double scale = 1;
  for (int pass = 0; pass < 2; ++pass) {
    const double s = std::cbrt(volume / enclosed_volume(mesh, Y));
    Y = (s * (Y.colwise() - centre)).colwise() + centre;
    scale *= s;
  }
  return scale;
}

double worst_aspect_ratio(const TriangleMesh& mesh, const Positions& X) {
  double worst = 0;
  for (const Triangle& t : mesh.triangles()) {
    const double a = (X.col(t[1]) - X.col(t[2])).norm(), b = (X.col(t[2]) - X.col(t[0])).norm(),
                 c = (X.col(t[0]) - X.col(t[1])).norm();
    const double s = 0.5 * (a + b + c);
    const double area = std::sqrt(std::max(s * (s - a) * (s - b) * (s - c), 0.0));
    const double inradius = area / s;
    worst = std::max(worst, std::max({a, b, c}) / (2 * std::sqrt(3.0) * inradius));
  }
  return worst;
}

}  // namespace activesurf
