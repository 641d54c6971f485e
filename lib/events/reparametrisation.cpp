#include "events/reparametrisation.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <algorithm>
#include <array>
#include <stdexcept>
#include <vector>

#include "events/mesh_energy.hpp"
#include "geometry/surface_integrals.hpp"
#include "mesh/mesh_quality.hpp"
#include "subdivision/box_spline.hpp"

namespace activesurf {
namespace {

// Scalar mass matrix M_ab = int B_a B_b dS and the normal coupling N_(a,alpha) b =
// int n^alpha B_a B_b dS, assembled together as the saddle matrix [[M x I3, N], [N^T, 0]].
// Each element's integrals are summed over its quadrature points first, so the triplets are
// per element, not per point (their sorting was most of a reparametrisation's time).
Eigen::SparseMatrix<double> saddle_matrix(const BasisTable& table, const Eigen::Matrix3Xd& X,
                                          Eigen::SparseMatrix<double>* scalar_mass) {
  const int n = static_cast<int>(X.cols());
  std::vector<Eigen::Triplet<double>> t, m;
  const std::size_t per_element = static_cast<std::size_t>(table.max_controls()) * table.max_controls();
  t.reserve(static_cast<std::size_t>(table.num_elements()) * per_element * 9);
  m.reserve(static_cast<std::size_t>(table.num_elements()) * per_element);
  Eigen::MatrixXd w;
  std::array<Eigen::MatrixXd, 3> wn;
  // for_each_surface_point visits an element's points one after another: sum them from its
  // first, scatter at its last.
  for_each_surface_point(table, X, [&](int e, int q, const SurfacePoint& p, double dS) {
    const auto c = table.controls(e);
    const auto K = static_cast<Eigen::Index>(c.size());
    if (q == 0) {
      w.setZero(K, K);
      for (auto& x : wn) x.setZero(K, K);
    }
    const auto value = table.shape_matrix(e, q).row(kValue);
    const Eigen::MatrixXd outer = dS * value.transpose() * value;
    w += outer;
    for (int k = 0; k < 3; ++k) wn[k] += p.n[k] * outer;
    if (q + 1 < table.num_points()) return;
    for (Eigen::Index a = 0; a < K; ++a)
      for (Eigen::Index b = 0; b < K; ++b) {
        m.emplace_back(c[a], c[b], w(a, b));
        for (int k = 0; k < 3; ++k) {
          t.emplace_back(3 * c[a] + k, 3 * c[b] + k, w(a, b));
          t.emplace_back(3 * c[a] + k, 3 * n + c[b], wn[k](a, b));
          t.emplace_back(3 * n + c[b], 3 * c[a] + k, wn[k](a, b));
        }
      }
  });
  Eigen::SparseMatrix<double> A(4 * n, 4 * n);
  A.setFromTriplets(t.begin(), t.end());
  scalar_mass->resize(n, n);
  scalar_mass->setFromTriplets(m.begin(), m.end());
  return A;
}

double mean_edge_length(const TriangleMesh& mesh, const Eigen::Matrix3Xd& X) {
  double h = 0;
  for (const auto& e : mesh.edges()) h += (X.col(e.v0) - X.col(e.v1)).norm();
  return h / static_cast<double>(mesh.edges().size());
}

// L2 projection onto the basis of (v . grad) m, the rate at which the material field seen at
// a fixed mesh point changes when the mesh moves with v.
Eigen::Matrix3Xd advection_rate(const BasisTable& table, const Eigen::Matrix3Xd& X, const Eigen::Matrix3Xd& V,
                                const Eigen::Matrix3Xd& material,
                                const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>& mass) {
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(X.cols(), 3);
  for_each_surface_point(table, X, [&](int e, int q, const SurfacePoint& p, double dS) {
    const auto shape = table.shape_matrix(e, q);
    const auto c = table.controls(e);
    Eigen::Vector3d v = Eigen::Vector3d::Zero(), m1 = v, m2 = v;
    for (std::size_t a = 0; a < c.size(); ++a) {
      const auto i = static_cast<Eigen::Index>(a);
      v += shape(kValue, i) * V.col(c[a]);
      m1 += shape(kD1, i) * material.col(c[a]);
      m2 += shape(kD2, i) * material.col(c[a]);
    }
    const Eigen::Vector2d vi = p.ginv * Eigen::Vector2d(v.dot(p.e1), v.dot(p.e2));  // contravariant v^i
    const Eigen::Vector3d rate = vi[0] * m1 + vi[1] * m2;
    for (std::size_t a = 0; a < c.size(); ++a)
      rhs.row(c[a]) += shape(kValue, static_cast<Eigen::Index>(a)) * dS * rate.transpose();
  });
  return mass.solve(rhs).transpose();
}

}  // namespace

ReparametrisationReport reparametrise(const TriangleMesh& mesh, const BasisTable& table, Eigen::Matrix3Xd& X,
                                      const ReparametrisationOptions& o, Eigen::Matrix3Xd* material) {
  ReparametrisationReport r;
  const int n = static_cast<int>(X.cols());
  const double mean_area = mean_triangle_area(mesh, X);
  r.energy_before = mesh_energy(mesh, X, o.mu, o.lambda, mean_area).value;
  r.max_I_before = mesh_quality(mesh, X).max_I;
  double first_speed = 0;
  // The saddle matrix keeps its pattern: analyse it once, factorise it per evaluation.
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  bool analysed = false;
  // One evaluation of the mesh velocity (and the scalar mass matrix, for the advection).
  auto velocity = [&](const Eigen::Matrix3Xd& Y, Eigen::SparseMatrix<double>* scalar_mass) {
    const MeshEnergy f = mesh_energy(mesh, Y, o.mu, o.lambda, mean_area);
    Eigen::SparseMatrix<double> A = saddle_matrix(table, Y, scalar_mass);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(4 * n);
    for (int a = 0; a < n; ++a) b.segment<3>(3 * a) = -f.gradient.col(a);
    A.makeCompressed();
    if (!analysed) lu.analyzePattern(A), analysed = true;
    lu.factorize(A);
    if (lu.info() != Eigen::Success) throw std::runtime_error("reparametrisation: singular mesh-velocity system");
    const Eigen::VectorXd z = lu.solve(b);
    return Eigen::Matrix3Xd(Eigen::Map<const Eigen::Matrix3Xd>(z.data(), 3, n));
  };
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> mass;
  bool mass_analysed = false;
  auto advect = [&](const Eigen::Matrix3Xd& Y, const Eigen::Matrix3Xd& V, Eigen::SparseMatrix<double>& mass_matrix,
                    const Eigen::Matrix3Xd& m) {
    mass_matrix.makeCompressed();
    // The mass matrix is symmetric positive definite, its pattern the mesh's: a Cholesky
    // factorisation, analysed once.
    if (!mass_analysed) {
      mass.analyzePattern(mass_matrix);
      mass_analysed = true;
    }
    mass.factorize(mass_matrix);
    if (mass.info() != Eigen::Success) throw std::runtime_error("reparametrisation: singular mass matrix");
    return advection_rate(table, Y, V, m, mass);
  };
  for (r.iterations = 0; r.iterations < o.max_iterations; ++r.iterations) {
    // Heun's method in pseudo-time: the normal drift of an explicit step along a curved
    // surface is then third order in the step instead of second.
    Eigen::SparseMatrix<double> mass1, mass2;
    const Eigen::Matrix3Xd V1 = velocity(X, &mass1);
    const double speed = V1.colwise().norm().maxCoeff();
    if (r.iterations == 0) first_speed = speed;
    if (speed <= o.tolerance * first_speed || speed == 0) break;
    const double dt = o.max_move * mean_edge_length(mesh, X) / speed;
    const Eigen::Matrix3Xd X_trial = X + dt * V1;
    const Eigen::Matrix3Xd V2 = velocity(X_trial, &mass2);
    if (material) {
      const Eigen::Matrix3Xd k1 = advect(X, V1, mass1, *material);
      const Eigen::Matrix3Xd k2 = advect(X_trial, V2, mass2, *material + dt * k1);
      // The coefficient field at fixed mesh parameters must describe the material point
      // that the moving mesh point reaches: dm/dt = (v . grad) m.
      *material += 0.5 * dt * (k1 + k2);
    }
    X += 0.5 * dt * (V1 + V2);
  }
  r.energy_after = mesh_energy(mesh, X, o.mu, o.lambda, mean_area).value;
  r.max_I_after = mesh_quality(mesh, X).max_I;
  return r;
}

}  // namespace activesurf
