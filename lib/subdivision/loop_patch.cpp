#include "subdivision/loop_patch.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "subdivision/box_spline.hpp"

namespace activesurf {

double loop_limit_chi(int n) { return 1.0 / (n + 3.0 / (8.0 * loop_vertex_beta(n))); }

namespace {

// A piece of subdivided control mesh around the element being evaluated. Row r of
// `stencil` expresses local vertex r as a combination of the original control vertices.
struct LocalMesh {
  Eigen::MatrixXd stencil;
  std::vector<Triangle> triangles;
  Triangle element;

  int third(int i, int j) const {  // third vertex of the triangle traversing i->j
    for (const auto& t : triangles)
      for (int k = 0; k < 3; ++k)
        if (t[k] == i && t[(k + 1) % 3] == j) return t[(k + 2) % 3];
    return -1;
  }
  int valence(int v) const {
    return static_cast<int>(std::count_if(triangles.begin(), triangles.end(), [v](const Triangle& t) {
      return t[0] == v || t[1] == v || t[2] == v;
    }));
  }
  bool regular() const {
    return valence(element[0]) == 6 && valence(element[1]) == 6 && valence(element[2]) == 6;
  }
  // The 12 vertices of a regular patch in box-spline order (box_spline.hpp).
  std::array<int, 12> regular_order() const {
    const int a = element[0], b = element[1], c = element[2];
    std::array<int, 12> r{};
    r[3] = a;
    r[6] = b;
    r[7] = c;
    r[2] = third(b, a);
    r[4] = third(a, c);
    r[10] = third(c, b);
    r[0] = third(r[2], a);
    r[1] = third(r[0], a);
    r[5] = third(b, r[2]);
    r[9] = third(b, r[5]);
    r[8] = third(r[4], c);
    r[11] = third(r[8], c);
    if (std::find(r.begin(), r.end(), -1) != r.end())
      throw std::logic_error("regular Loop patch is incomplete");
    return r;
  }
};

// Corners of the four children in the parent's (s1, s2) coordinates; children 0-2 keep the
// parent's corner k as their first corner, child 3 is the middle triangle.
const std::array<std::array<Eigen::Vector2d, 3>, 4> kChildCorners = {{
    {Eigen::Vector2d(0, 0), Eigen::Vector2d(0.5, 0), Eigen::Vector2d(0, 0.5)},
    {Eigen::Vector2d(1, 0), Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(0.5, 0)},
    {Eigen::Vector2d(0, 1), Eigen::Vector2d(0, 0.5), Eigen::Vector2d(0.5, 0.5)},
    {Eigen::Vector2d(0.5, 0), Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(0, 0.5)},
}};

int child_containing(const Eigen::Vector2d& s) {
  const double u = 1.0 - s[0] - s[1];
  if (u >= 0.5) return 0;
  if (s[0] >= 0.5) return 1;
  if (s[1] >= 0.5) return 2;
  return 3;
}

// One step of Loop subdivision of `m`, keeping the part of the refined mesh that the
// patch of `child` needs: vertex points of the element corners and edge points of the
// edges around them, whose Loop masks lie entirely inside `m`.
LocalMesh refine(const LocalMesh& m, int child) {
  std::vector<Eigen::RowVectorXd> rows;
  std::map<int, int> vertex_point;                 // old corner -> new vertex
  std::map<std::pair<int, int>, int> edge_point;   // old edge (min, max) -> new vertex

  for (int v : m.element) {
    std::vector<int> ring;
    for (const auto& t : m.triangles)
      for (int k = 0; k < 3; ++k)
        if (t[k] == v) ring.push_back(t[(k + 1) % 3]);
    const int valence = static_cast<int>(ring.size());
    const double beta = loop_vertex_beta(valence);
    Eigen::RowVectorXd r = (1.0 - valence * beta) * m.stencil.row(v);
    for (int w : ring) r += beta * m.stencil.row(w);
    vertex_point[v] = static_cast<int>(rows.size());
    rows.push_back(r);
  }
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const int i = t[k], j = t[(k + 1) % 3];
      const auto key = std::minmax(i, j);
      if (edge_point.count(key)) continue;
      const int l = m.third(j, i);
      if (l < 0) continue;  // edge on the rim of the local mesh: its mask is incomplete
      const int kk = t[(k + 2) % 3];
      edge_point[key] = static_cast<int>(rows.size());
      rows.push_back(0.375 * (m.stencil.row(i) + m.stencil.row(j)) +
                     0.125 * (m.stencil.row(kk) + m.stencil.row(l)));
    }

  auto vp = [&](int v) { auto it = vertex_point.find(v); return it == vertex_point.end() ? -1 : it->second; };
  auto ep = [&](int i, int j) { auto it = edge_point.find(std::minmax(i, j)); return it == edge_point.end() ? -1 : it->second; };

  std::vector<Triangle> refined;
  for (const auto& t : m.triangles) {
    const int c0 = vp(t[0]), c1 = vp(t[1]), c2 = vp(t[2]);
    const int m01 = ep(t[0], t[1]), m12 = ep(t[1], t[2]), m20 = ep(t[2], t[0]);
    for (const Triangle& c : {Triangle{c0, m01, m20}, Triangle{c1, m12, m01},
                              Triangle{c2, m20, m12}, Triangle{m01, m12, m20}})
      if (c[0] >= 0 && c[1] >= 0 && c[2] >= 0) refined.push_back(c);
  }

  const auto& e = m.element;
  Triangle target;
  switch (child) {
    case 0: target = {vp(e[0]), ep(e[0], e[1]), ep(e[2], e[0])}; break;
    case 1: target = {vp(e[1]), ep(e[1], e[2]), ep(e[0], e[1])}; break;
    case 2: target = {vp(e[2]), ep(e[2], e[0]), ep(e[1], e[2])}; break;
    default: target = {ep(e[0], e[1]), ep(e[1], e[2]), ep(e[2], e[0])}; break;
  }

  // Keep the triangles touching the child's corners and renumber their vertices compactly.
  LocalMesh out;
  std::map<int, int> renumber;
  auto local = [&](int v) {
    auto [it, inserted] = renumber.emplace(v, static_cast<int>(renumber.size()));
    return it->second;
  };
  for (int v : target) local(v);
  for (const auto& t : refined) {
    if (std::none_of(t.begin(), t.end(), [&](int v) { return v == target[0] || v == target[1] || v == target[2]; }))
      continue;
    out.triangles.push_back({local(t[0]), local(t[1]), local(t[2])});
  }
  out.element = {0, 1, 2};
  out.stencil.resize(static_cast<Eigen::Index>(renumber.size()), m.stencil.cols());
  for (const auto& [old_id, new_id] : renumber) out.stencil.row(new_id) = rows[old_id];
  return out;
}

}  // namespace

LoopPatch::LoopPatch(const TriangleMesh& mesh, int element) {
  const Triangle& corners = mesh.triangle(element);
  std::vector<int> tris;
  for (int v : corners)
    for (int t : mesh.vertex_triangles(v)) tris.push_back(t);
  std::sort(tris.begin(), tris.end());
  tris.erase(std::unique(tris.begin(), tris.end()), tris.end());

  std::vector<int> verts;
  for (int t : tris)
    for (int v : mesh.triangle(t)) verts.push_back(v);
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  auto local = [&](int v) {
    return static_cast<int>(std::lower_bound(verts.begin(), verts.end(), v) - verts.begin());
  };
  for (int t : tris) {
    const auto& g = mesh.triangle(t);
    triangles_.push_back({local(g[0]), local(g[1]), local(g[2])});
  }
  element_ = {local(corners[0]), local(corners[1]), local(corners[2])};
  regular_ = mesh.is_regular(corners[0]) && mesh.is_regular(corners[1]) && mesh.is_regular(corners[2]);

  if (regular_) {
    // Store the controls in box-spline order so evaluation needs no gather.
    LocalMesh m{Eigen::MatrixXd(), triangles_, element_};
    const auto order = m.regular_order();
    std::vector<int> inverse(verts.size());
    for (int k = 0; k < 12; ++k) inverse[order[k]] = k;
    for (auto& t : triangles_)
      for (int& v : t) v = inverse[v];
    for (int& v : element_) v = inverse[v];
    controls_.resize(12);
    for (int k = 0; k < 12; ++k) controls_[k] = verts[order[k]];
  } else {
    controls_ = verts;
  }
}

PatchShape LoopPatch::evaluate(const Eigen::Vector2d& s_in, int forced_levels) const {
  const int K = static_cast<int>(controls_.size());
  if (regular_ && forced_levels <= 0) return box_spline_shape(s_in);

  LocalMesh m{Eigen::MatrixXd::Identity(K, K), triangles_, element_};
  Eigen::Vector2d t = s_in;
  Eigen::Matrix2d A = Eigen::Matrix2d::Identity();  // s = s0 + A t
  constexpr int kMaxLevels = 48;
  int level = 0;
  while (level < forced_levels || !m.regular()) {
    if (++level > kMaxLevels)
      throw std::domain_error("Loop patch evaluated at an extraordinary vertex (s = (" +
                              std::to_string(s_in[0]) + ", " + std::to_string(s_in[1]) +
                              ")); its basis is defined there only as a limit");
    const int child = child_containing(t);
    const auto& c = kChildCorners[child];
    Eigen::Matrix2d J;
    J << c[1] - c[0], c[2] - c[0];
    t = J.inverse() * (t - c[0]);
    A = A * J;
    m = refine(m, child);
  }

  const auto order = m.regular_order();
  const RegularShape local = box_spline_shape(t);
  Eigen::Matrix<double, 12, Eigen::Dynamic> S(12, K);
  for (int k = 0; k < 12; ++k) S.row(k) = m.stencil.row(order[k]);
  PatchShape shape = local * S;  // derivatives still with respect to t

  // Chain rule back to s: d/ds = A^{-T} d/dt, d2/ds2 = A^{-T} (d2/dt2) A^{-1}.
  const Eigen::Matrix2d Ait = A.inverse().transpose();
  for (int a = 0; a < K; ++a) {
    const Eigen::Vector2d d = Ait * shape.block<2, 1>(kD1, a);
    Eigen::Matrix2d H;
    H << shape(kD11, a), shape(kD12, a), shape(kD12, a), shape(kD22, a);
    const Eigen::Matrix2d Hs = Ait * H * Ait.transpose();
    shape(kD1, a) = d[0];
    shape(kD2, a) = d[1];
    shape(kD11, a) = Hs(0, 0);
    shape(kD12, a) = Hs(0, 1);
    shape(kD22, a) = Hs(1, 1);
  }
  return shape;
}

}  // namespace activesurf
