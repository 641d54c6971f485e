#include <gtest/gtest.h>

#include "mesh/icosphere.hpp"
#include "mesh/mesh_error.hpp"
#include "mesh/mesh_validation.hpp"

using namespace activesurf;

namespace {

// Builds the mesh and returns the validation message ("" when valid).
std::string error_of(int nv, std::vector<Triangle> tris) {
  try {
    TriangleMesh m(nv, std::move(tris));
    validate_loop_patches(m);
  } catch (const MeshError& e) {
    return e.what();
  }
  return "";
}

std::vector<Triangle> icosphere_triangles(int level) { return make_icosphere(level).mesh.triangles(); }

}  // namespace

TEST(MeshValidation, AcceptsIcospheresFromLevelOne) {
  EXPECT_EQ(error_of(42, icosphere_triangles(1)), "");
  EXPECT_EQ(error_of(162, icosphere_triangles(2)), "");
}

TEST(MeshValidation, RejectsOpenMeshNamingTheEdge) {
  auto tris = icosphere_triangles(1);
  tris.pop_back();
  const std::string msg = error_of(42, tris);
  EXPECT_NE(msg.find("not closed"), std::string::npos) << msg;
  EXPECT_NE(msg.find("edge ("), std::string::npos) << msg;
}

TEST(MeshValidation, RejectsNonManifoldEdge) {
  auto tris = icosphere_triangles(1);
  const Triangle t = tris[0];
  tris.push_back({t[0], t[1], 42});  // a fin on edge (t0, t1), with a new vertex
  tris.push_back({t[1], t[0], 42});
  const std::string msg = error_of(43, tris);
  EXPECT_NE(msg.find("non-manifold edge"), std::string::npos) << msg;
}

TEST(MeshValidation, RejectsInconsistentOrientationNamingBothTriangles) {
  auto tris = icosphere_triangles(1);
  std::swap(tris[5][1], tris[5][2]);
  const std::string msg = error_of(42, tris);
  EXPECT_NE(msg.find("inconsistent orientation"), std::string::npos) << msg;
  EXPECT_NE(msg.find("5"), std::string::npos) << msg;
}

TEST(MeshValidation, RejectsNonManifoldVertex) {
  // Two tetrahedra touching at vertex 0 only.
  const std::vector<Triangle> tris = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3},
                                      {0, 5, 4}, {0, 4, 6}, {0, 6, 5}, {4, 5, 6}};
  const std::string msg = error_of(7, tris);
  EXPECT_NE(msg.find("non-manifold vertex 0"), std::string::npos) << msg;
}

TEST(MeshValidation, RejectsTriangleWithTwoIrregularVertices) {
  const std::string msg = error_of(12, icosphere_triangles(0));  // icosahedron: all valence 5
  EXPECT_NE(msg.find("triangle 0 has 3 irregular vertices"), std::string::npos) << msg;
  EXPECT_NE(msg.find("valence 5"), std::string::npos) << msg;
}

TEST(MeshValidation, RejectsBadIndicesDegenerateTrianglesAndUnusedVertices) {
  EXPECT_NE(error_of(3, {{0, 1, 7}}).find("references vertex 7"), std::string::npos);
  EXPECT_NE(error_of(3, {{0, 1, 1}}).find("degenerate"), std::string::npos);
  EXPECT_NE(error_of(43, icosphere_triangles(1)).find("vertex 42 belongs to no triangle"), std::string::npos);
}
