#include <gtest/gtest.h>

#include "mesh/icosphere.hpp"
#include "mesh/mesh_error.hpp"

using namespace activesurf;

TEST(Icosphere, VertexEdgeTriangleCountsFollowTheRefinementLaw) {
  for (int level = 0; level <= 4; ++level) {
    const ControlMesh ico = make_icosphere(level);
    const int p = 1 << (2 * level);  // 4^level
    EXPECT_EQ(ico.mesh.num_vertices(), 10 * p + 2);
    EXPECT_EQ(ico.mesh.num_triangles(), 20 * p);
    EXPECT_EQ(static_cast<int>(ico.mesh.edges().size()), 30 * p);
    int irregular = 0;
    for (int v = 0; v < ico.mesh.num_vertices(); ++v) {
      if (!ico.mesh.is_regular(v)) {
        ++irregular;
        EXPECT_EQ(ico.mesh.valence(v), 5);
      }
      EXPECT_NEAR(ico.positions.col(v).norm(), 1.0, 1e-14);
    }
    EXPECT_EQ(irregular, 12);
  }
}

TEST(Icosphere, TrianglesAreCounterClockwiseSeenFromOutside) {
  const ControlMesh ico = make_icosphere(2);
  for (const auto& t : ico.mesh.triangles()) {
    const Eigen::Vector3d a = ico.positions.col(t[0]), b = ico.positions.col(t[1]),
                          c = ico.positions.col(t[2]);
    EXPECT_GT((b - a).cross(c - a).dot(a + b + c), 0.0);
  }
}

TEST(TriangleMesh, OneRingsAreOrderedCounterClockwise) {
  const ControlMesh ico = make_icosphere(2);
  const auto& m = ico.mesh;
  for (int v = 0; v < m.num_vertices(); ++v) {
    const auto ring = m.neighbours(v);
    const auto tris = m.vertex_triangles(v);
    ASSERT_EQ(ring.size(), tris.size());
    for (std::size_t k = 0; k < ring.size(); ++k) {
      // Triangle k is (v, ring[k], ring[k+1]) up to rotation.
      EXPECT_EQ(m.third_vertex(v, ring[k]), ring[(k + 1) % ring.size()]);
      const auto& t = m.triangle(tris[k]);
      EXPECT_NE(std::find(t.begin(), t.end(), v), t.end());
      EXPECT_NE(std::find(t.begin(), t.end(), ring[k]), t.end());
    }
  }
  EXPECT_EQ(m.third_vertex(0, 0), -1);
}

TEST(TriangleMesh, EveryEdgeKnowsBothTriangles) {
  const ControlMesh ico = make_icosphere(1);
  for (const auto& e : ico.mesh.edges()) {
    ASSERT_GE(e.t1, 0);
    for (int t : {e.t0, e.t1}) {
      const auto& tri = ico.mesh.triangle(t);
      EXPECT_NE(std::find(tri.begin(), tri.end(), e.v0), tri.end());
      EXPECT_NE(std::find(tri.begin(), tri.end(), e.v1), tri.end());
    }
  }
}

TEST(TriangleMesh, FlatTrianglesReadBackAsTheMeshsTrianglesAndBadIndicesAreRefused) {
  const ControlMesh ico = make_icosphere(1);
  const std::vector<int> flat = flat_triangles(ico.mesh.triangles());
  ASSERT_EQ(flat.size(), 3u * ico.mesh.num_triangles());
  EXPECT_EQ(flat[3 * 7 + 2], ico.mesh.triangle(7)[2]);  // triangle by triangle, in order
  EXPECT_EQ(triangles_from_flat(flat, ico.mesh.num_vertices()), ico.mesh.triangles());
  std::vector<int> short_by_one(flat.begin(), flat.end() - 1);
  EXPECT_THROW(triangles_from_flat(short_by_one, ico.mesh.num_vertices()), MeshError);
  std::vector<int> out_of_range = flat;
  out_of_range[4] = ico.mesh.num_vertices();
  EXPECT_THROW(triangles_from_flat(out_of_range, ico.mesh.num_vertices()), MeshError);
  out_of_range[4] = -1;
  EXPECT_THROW(triangles_from_flat(out_of_range, ico.mesh.num_vertices()), MeshError);
}
