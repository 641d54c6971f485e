// Independent check of our Loop evaluation against OpenSubdiv's Bfr (Debian libosd-dev).
// On regular faces Bfr evaluates the same box spline; on faces with a valence-5 corner it
// refines to regular sub-patches (approximation level 8 here), exact at these points.
//
// Finding (OpenSubdiv 3.5.0, Debian 12): on irregular Loop faces Bfr's second-derivative
// stencils disagree with ours by O(1) (often by sign) even at approximation level 8, while
// values and first derivatives agree. Ours pass central finite differences of our own
// first derivatives (LoopPatch.DerivativesOnIrregularPatchesMatchFiniteDifferences) and give
// H within 1.3 % of 2/R next to valence-5 vertices of a sphere, so on irregular faces only
// values and first derivatives are compared; the second-derivative gap is printed.
#include <gtest/gtest.h>

#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/bfr/surface.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <memory>

#include "mesh/icosphere.hpp"
#include "subdivision/basis_table.hpp"

using namespace activesurf;
using namespace OpenSubdiv;

namespace {

std::unique_ptr<Far::TopologyRefiner> loop_refiner(const TriangleMesh& mesh) {
  std::vector<int> verts_per_face(mesh.num_triangles(), 3), indices;
  for (const auto& t : mesh.triangles()) indices.insert(indices.end(), t.begin(), t.end());
  Far::TopologyDescriptor desc;
  desc.numVertices = mesh.num_vertices();
  desc.numFaces = mesh.num_triangles();
  desc.numVertsPerFace = verts_per_face.data();
  desc.vertIndicesPerFace = indices.data();
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  return std::unique_ptr<Far::TopologyRefiner>(
      Factory::Create(desc, Factory::Options(Sdc::SCHEME_LOOP, Sdc::Options())));
}

// Largest difference between our shape data and Bfr's stencils over all points of a face.
double max_difference(const BasisTable& table, const Bfr::Surface<double>& surface, int face,
                      int num_vertices, int rows) {
  const int n = surface.GetNumControlPoints();
  std::vector<int> cvs(n);
  surface.GetControlPointIndices(cvs.data());
  std::vector<double> s[6];
  for (auto& v : s) v.resize(n);
  double worst = 0;
  for (int q = 0; q < table.num_points(); ++q) {
    const double uv[2] = {table.rule().points[q][0], table.rule().points[q][1]};
    surface.EvaluateStencil(uv, s[0].data(), s[1].data(), s[2].data(), s[3].data(), s[4].data(), s[5].data());
    std::vector<double> dense(6 * num_vertices, 0.0);
    for (int r = 0; r < 6; ++r)
      for (int k = 0; k < n; ++k) dense[6 * cvs[k] + r] += s[r][k];
    const auto ours = table.shape_matrix(face, q);
    const auto controls = table.controls(face);
    for (std::size_t a = 0; a < controls.size(); ++a)
      for (int r = 0; r < 6; ++r) {
        if (r < rows) worst = std::max(worst, std::abs(ours(r, a) - dense[6 * controls[a] + r]));
        dense[6 * controls[a] + r] = 0;
      }
    for (int k = 0; k < num_vertices; ++k)  // the supports must match
      for (int r = 0; r < rows; ++r) worst = std::max(worst, std::abs(dense[6 * k + r]));
  }
  return worst;
}

}  // namespace

TEST(OpenSubdivCrossCheck, RegularFacesMatchFullyIrregularFacesInValuesAndFirstDerivatives) {
  const ControlMesh ico = make_icosphere(2);
  const BasisTable table(ico.mesh, triangle_rule(12));
  const auto refiner = loop_refiner(ico.mesh);
  Bfr::SurfaceFactory::Options options;
  options.SetApproxLevelSmooth(8);
  const Bfr::RefinerSurfaceFactory<> factory(*refiner, options);
  double regular = 0, irregular = 0, irregular_second = 0;
  for (int f = 0; f < ico.mesh.num_triangles(); ++f) {
    Bfr::Surface<double> surface;
    ASSERT_TRUE(factory.InitVertexSurface<double>(f, &surface));
    const int nv = ico.mesh.num_vertices();
    if (surface.IsRegular()) {
      regular = std::max(regular, max_difference(table, surface, f, nv, 6));
    } else {
      irregular = std::max(irregular, max_difference(table, surface, f, nv, 3));
      irregular_second = std::max(irregular_second, max_difference(table, surface, f, nv, 6));
    }
  }
  std::printf("max |ours - Bfr|: regular faces %.2e; irregular faces %.2e (values, first "
              "derivatives), %.2e (with second derivatives)\n", regular, irregular, irregular_second);
  EXPECT_LT(regular, 1e-12);
  EXPECT_LT(irregular, 1e-12);
}
