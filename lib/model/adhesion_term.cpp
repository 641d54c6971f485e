#include "model/adhesion_term.hpp"

#include <cmath>
#include <vector>

namespace activesurf {
namespace {

using Vec9 = Eigen::Matrix<double, 9, 1>;
using Mat9 = Eigen::Matrix<double, 9, 9>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using PointGeometry = InteractionPoint;

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// J = |m|, m = a x b. dm = -[b]x da + [a]x db; d2J = dm^T (I - n n^T) dm / J + 2 n . (da x db).
PointGeometry geometry_of(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double w,
                          bool second) {
  PointGeometry g;
  g.x = x;
  g.w = w;
  const Eigen::Vector3d m = a.cross(b);
  g.J = m.norm();
  const Eigen::Vector3d n = m / g.J;
  g.dJ << b.cross(n), n.cross(a);
  if (second) {
    Eigen::Matrix<double, 3, 6> M;
    M << -skew(b), skew(a);
    g.d2J = M.transpose() * (Eigen::Matrix3d::Identity() - n * n.transpose()) * M / g.J;
    g.d2J.block<3, 3>(0, 3) -= skew(n);
    g.d2J.block<3, 3>(3, 0) += skew(n);
  }
  return g;
}

std::vector<PointGeometry> points_of(const BasisTable& t, int e, const Positions& X, bool second) {
  std::vector<PointGeometry> out;
  const auto c = t.controls(e);
  for (int q = 0; q < t.num_points(); ++q) {
    const auto s = t.shape_matrix(e, q);
    Eigen::Matrix3d z = Eigen::Matrix3d::Zero();  // columns x, e1, e2
    for (std::size_t a = 0; a < c.size(); ++a) z += X.col(c[a]) * s.block<3, 1>(0, static_cast<Eigen::Index>(a)).transpose();
    out.push_back(geometry_of(z.col(0), z.col(1), z.col(2), 0.5 * t.rule().weights[q], second));
  }
  return out;
}

// The point-pair density g = phi(|x_q - x_p|) J_q J_p: its gradient in (z_q, z_p) and, when
// asked, its Hessian blocks (qq, qp, pp), each 9 x 9 in the order (x, e_1, e_2).
struct PointPair {
  double g;
  Vec9 gq, gp;
  Mat9 hqq, hqp, hpp;
};

PointPair point_pair(const AdhesionPotential::Value& phi, const Eigen::Vector3d& u, double r, const PointGeometry& q,
                     const PointGeometry& p, bool second) {
  PointPair o;
  const double JJ = q.J * p.J;
  o.g = phi.phi * JJ;
  o.gq << phi.dphi * JJ * u, phi.phi * p.J * q.dJ;
  o.gp << -phi.dphi * JJ * u, phi.phi * q.J * p.dJ;
  if (!second) return o;
  const Eigen::Matrix3d uu = u * u.transpose();
  const Eigen::Matrix3d K = JJ * (phi.d2phi * uu + (phi.dphi / r) * (Eigen::Matrix3d::Identity() - uu));
  const Eigen::Matrix<double, 3, 6> xq_eq = phi.dphi * p.J * u * q.dJ.transpose();
  const Eigen::Matrix<double, 3, 6> xq_ep = phi.dphi * q.J * u * p.dJ.transpose();
  o.hqq << K, xq_eq, xq_eq.transpose(), phi.phi * p.J * q.d2J;
  o.hpp << K, -xq_ep, -xq_ep.transpose(), phi.phi * q.J * p.d2J;
  o.hqp << -K, xq_ep, -xq_eq.transpose(), phi.phi * q.dJ * p.dJ.transpose();
  return o;
}

// Point variables z = (x, e_1, e_2) depend on the element dofs through P = S (x) I_3, with S
// the 3 x K rows (N_a, N_a,1, N_a,2) of the shape matrix: P(3 s + k, 3 b + k) = S(s, b).
// The products below use that structure instead of forming P.

// M P for a 9-row M: column 3 b + k is sum_t S(t, b) M(:, 3 t + k).
Eigen::Matrix<double, 9, Eigen::Dynamic> times_P(const Mat9& M, const ShapeView& S) {
  const auto K = S.cols();
  Eigen::Matrix<double, 9, Eigen::Dynamic> out(9, 3 * K);
  for (Eigen::Index b = 0; b < K; ++b)
    out.middleCols<3>(3 * b) = S(0, b) * M.middleCols<3>(0) + S(1, b) * M.middleCols<3>(3) + S(2, b) * M.middleCols<3>(6);
  return out;
}

// out += P^T M for M with 9 rows: row 3 a + k gets sum_s S(s, a) M(3 s + k, :).
void add_Pt_times(Eigen::MatrixXd& out, const ShapeView& S, const Eigen::Matrix<double, 9, Eigen::Dynamic>& M) {
  for (Eigen::Index a = 0; a < S.cols(); ++a)
    out.middleRows<3>(3 * a) += S(0, a) * M.middleRows<3>(0) + S(1, a) * M.middleRows<3>(3) + S(2, a) * M.middleRows<3>(6);
}

void add_Pt_times(Eigen::VectorXd& out, const ShapeView& S, const Vec9& g) {
  for (Eigen::Index a = 0; a < S.cols(); ++a)
    out.segment<3>(3 * a) += S(0, a) * g.segment<3>(0) + S(1, a) * g.segment<3>(3) + S(2, a) * g.segment<3>(6);
}

}  // namespace

InteractionPoints AdhesionTerm::element_points(const BasisTable& t, int e, const Positions& X, bool second) const {
  return points_of(t, e, X, second);
}

double AdhesionTerm::pair_value(const InteractionPoints& A, const InteractionPoints& B) const {
  double sum = 0;
  for (const auto& q : A)
    for (const auto& p : B) {
      const double r = (q.x - p.x).norm();
      if (r >= phi_.cutoff()) continue;
      sum += q.w * p.w * phi_(r).phi * q.J * p.J;
    }
  return sum;
}

double AdhesionTerm::pair_value(const BasisTable& tI, int e, const Positions& XI, const BasisTable& tJ, int f,
                                const Positions& XJ) const {
  return pair_value(points_of(tI, e, XI, false), points_of(tJ, f, XJ, false));
}

PairDerivatives AdhesionTerm::pair_derivatives(const BasisTable& tI, int e, const Positions& XI, const BasisTable& tJ,
                                               int f, const Positions& XJ, bool hessian) const {
  return pair_derivatives(tI, e, points_of(tI, e, XI, hessian), tJ, f, points_of(tJ, f, XJ, hessian), hessian);
}

PairDerivatives AdhesionTerm::pair_derivatives(const BasisTable& tI, int e, const InteractionPoints& A,
                                               const BasisTable& tJ, int f, const InteractionPoints& B,
                                               bool hessian) const {
  const int nq = static_cast<int>(A.size()), np = static_cast<int>(B.size());
  const int nI = 3 * static_cast<int>(tI.controls(e).size()), nJ = 3 * static_cast<int>(tJ.controls(f).size());
  // Point-variable sums first, spread onto the dofs once per point:
  //   grad_I = sum_q P_q^T gq_q,  H_II = sum_q P_q^T (sum_p hqq) P_q,
  //   H_IJ = sum_q P_q^T (sum_p hqp P_p),  H_JJ = sum_p P_p^T (sum_q hpp) P_p.
  std::vector<Vec9> gq(nq, Vec9::Zero()), gp(np, Vec9::Zero());
  std::vector<Mat9> hqq, hpp;
  std::vector<Eigen::Matrix<double, 9, Eigen::Dynamic>> hqp_P;
  if (hessian) {
    hqq.assign(nq, Mat9::Zero());
    hpp.assign(np, Mat9::Zero());
    hqp_P.assign(nq, Eigen::Matrix<double, 9, Eigen::Dynamic>::Zero(9, nJ));
  }
  PairDerivatives out;
  bool any = false;
  for (int q = 0; q < nq; ++q)
    for (int p = 0; p < np; ++p) {
      const Eigen::Vector3d d = A[q].x - B[p].x;
      const double r = d.norm();
      if (r >= phi_.cutoff()) continue;
      any = true;
      const double w = A[q].w * B[p].w;
      const PointPair o = point_pair(phi_(r), d / r, r, A[q], B[p], hessian);
      out.value += w * o.g;
      gq[q] += w * o.gq;
      gp[p] += w * o.gp;
      if (!hessian) continue;
      hqq[q] += w * o.hqq;
      hpp[p] += w * o.hpp;
      hqp_P[q] += times_P(w * o.hqp, tJ.shape_matrix(f, p));
    }
  out.grad_I = Eigen::VectorXd::Zero(nI);
  out.grad_J = Eigen::VectorXd::Zero(nJ);
  if (hessian) {
    out.H_II = Eigen::MatrixXd::Zero(nI, nI);
    out.H_IJ = Eigen::MatrixXd::Zero(nI, nJ);
    out.H_JJ = Eigen::MatrixXd::Zero(nJ, nJ);
  }
  if (!any) return out;
  for (int q = 0; q < nq; ++q) {
    const auto S = tI.shape_matrix(e, q);
    add_Pt_times(out.grad_I, S, gq[q]);
    if (!hessian) continue;
    add_Pt_times(out.H_II, S, times_P(hqq[q], S));
    add_Pt_times(out.H_IJ, S, hqp_P[q]);
  }
  for (int p = 0; p < np; ++p) {
    const auto S = tJ.shape_matrix(f, p);
    add_Pt_times(out.grad_J, S, gp[p]);
    if (hessian) add_Pt_times(out.H_JJ, S, times_P(hpp[p], S));
  }
  return out;
}

}  // namespace activesurf
