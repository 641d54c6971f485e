#include "model/adhesion_term.hpp"

#include "model/invariant_chain.hpp"

#include <cmath>

namespace activesurf {
namespace {

// J = |m|, m = a x b. dm = -[b]x da + [a]x db; d2J = dm^T (I - n n^T) dm / J + 2 n . (da x db).
void geometry_of(const Eigen::Vector3d& a, const Eigen::Vector3d& b, bool second, InteractionPoint& g) {
  const Eigen::Vector3d m = a.cross(b);
  g.J = m.norm();
  const Eigen::Vector3d n = m / g.J;
  // Two segment assignments, not a comma initialiser: GCC 12 flags the vectorised copy of
  // the 3-vector temporaries into the 6-vector as out of bounds (-Warray-bounds, a false positive).
  g.dJ.head<3>() = b.cross(n);
  g.dJ.tail<3>() = n.cross(a);
  if (second) {
    Eigen::Matrix<double, 3, 6> M;
    M << -cross_matrix(b), cross_matrix(a);
    g.d2J = M.transpose() * (Eigen::Matrix3d::Identity() - n * n.transpose()) * M / g.J;
    g.d2J.block<3, 3>(0, 3) -= cross_matrix(n);
    g.d2J.block<3, 3>(3, 0) += cross_matrix(n);
  }
}

// Component-blocked (k K + a) to table order (3 a + k), for the reference form.
Eigen::VectorXd interleaved(const Eigen::VectorXd& v, int K) {
  Eigen::VectorXd out(3 * K);
  for (int a = 0; a < K; ++a)
    for (int k = 0; k < 3; ++k) out[3 * a + k] = v[k * K + a];
  return out;
}
Eigen::MatrixXd interleaved(const Eigen::MatrixXd& H, int KI, int KJ) {
  Eigen::MatrixXd out(3 * KI, 3 * KJ);
  for (int a = 0; a < KI; ++a)
    for (int k = 0; k < 3; ++k)
      for (int b = 0; b < KJ; ++b)
        for (int l = 0; l < 3; ++l) out(3 * a + k, 3 * b + l) = H(k * KI + a, l * KJ + b);
  return out;
}

}  // namespace

void AdhesionTerm::prepare(const BasisTable& t, int e, const Positions& X, bool second, InteractionElement& out) const {
  const auto c = t.controls(e);
  const int K = static_cast<int>(c.size()), nq = t.num_points();
  out.num_controls = K;
  out.points.resize(nq);
  out.N.resize(nq, K);
  out.B.resize(nq, 3 * K);
  Eigen::Matrix<double, 3, Eigen::Dynamic> Xe(3, K);
  for (int a = 0; a < K; ++a) Xe.col(a) = X.col(c[a]);
  for (int q = 0; q < nq; ++q) {
    const auto S = t.shape_matrix(e, q);
    const Eigen::Matrix3d z = Xe * S.topRows<3>().transpose();  // columns x, e_1, e_2
    InteractionPoint& p = out.points[q];
    p.x = z.col(0);
    p.w = 0.5 * t.rule().weights[q];
    geometry_of(z.col(1), z.col(2), second, p);
    out.N.row(q) = S.row(0);
    for (int k = 0; k < 3; ++k) out.B.row(q).segment(k * K, K) = p.dJ[k] * S.row(1) + p.dJ[3 + k] * S.row(2);
  }
  out.x.resize(nq, 3);
  for (int q = 0; q < nq; ++q) out.x.row(q) = out.points[q].x.transpose();
  out.centre = out.x.colwise().mean().transpose();
  out.radius = (out.x.rowwise() - out.centre.transpose()).rowwise().norm().maxCoeff();
  clear_sums(out, second);
}

void AdhesionTerm::clear_sums(InteractionElement& E, bool second) {
  const int nq = static_cast<int>(E.points.size());
  E.A.setZero(nq);
  E.m.setZero(3, nq);
  if (second) E.K.assign(nq, Eigen::Matrix3d::Zero());
  else E.K.clear();
}

int AdhesionTerm::near_points(const InteractionElement& I, int q, const InteractionElement& J,
                              PairWorkspace& ws) const {
  const double cutoff = phi_.cutoff();
  const Eigen::Vector3d xq = I.x.row(q).transpose();
  if ((xq - J.centre).norm() >= cutoff + J.radius) return 0;
  const int np = static_cast<int>(J.x.rows());
  ws.r2 = (J.x.col(0).array() - xq.x()).square() + (J.x.col(1).array() - xq.y()).square() +
          (J.x.col(2).array() - xq.z()).square();
  // Room for padding the distances to whole chunks of the vectorised potential.
  const int room = np + AdhesionPotential::chunk;
  ws.near.resize(np);
  ws.r.resize(room);
  int n = 0;
  for (int p = 0; p < np; ++p)
    if (ws.r2[p] < cutoff * cutoff) {
      ws.near[n] = p;
      ws.r[n++] = std::sqrt(ws.r2[p]);
    }
  if (!n) return 0;
  const int padded = (n + AdhesionPotential::chunk - 1) / AdhesionPotential::chunk * AdhesionPotential::chunk;
  for (int k = n; k < padded; ++k) ws.r[k] = ws.r[0];
  ws.phi.resize(room);
  ws.dphi.resize(room);
  ws.d2phi.resize(room);
  phi_.evaluate(ws.r.data(), padded, ws.phi.data(), ws.dphi.data(), ws.d2phi.data());
  return n;
}

double AdhesionTerm::pair_energy(const InteractionElement& I, const InteractionElement& J, PairWorkspace& ws) const {
  double sum = 0;
  for (int q = 0; q < static_cast<int>(I.points.size()); ++q) {
    const int n = near_points(I, q, J, ws);
    for (int k = 0; k < n; ++k) {
      const int p = ws.near[k];
      sum += I.points[q].w * J.points[p].w * I.points[q].J * J.points[p].J * ws.phi[k];
    }
  }
  return sum;
}

double AdhesionTerm::add_pair(InteractionElement& I, InteractionElement& J, PairWorkspace& ws,
                              Eigen::MatrixXd* H_IJ) const {
  const int nq = static_cast<int>(I.points.size()), np = static_cast<int>(J.points.size());
  const double cutoff = phi_.cutoff();
  const bool cross = H_IJ != nullptr, second = !I.K.empty() && !J.K.empty();
  if ((I.centre - J.centre).norm() >= cutoff + I.radius + J.radius) {  // within the skin only
    if (cross) H_IJ->resize(0, 0);
    return 0;
  }
  if (cross) {
    ws.Phi.setZero(nq, np);
    for (auto& M : ws.Psi) M.setZero(nq, np);
    for (auto& M : ws.Omega) M.setZero(nq, np);
    for (auto& M : ws.Khat) M.setZero(nq, np);
  }
  constexpr int kl[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
  double value = 0;
  bool any = false;
  for (int q = 0; q < nq; ++q) {
    const InteractionPoint& a = I.points[q];
    const int n = near_points(I, q, J, ws);
    any = any || n > 0;
    for (int j = 0; j < n; ++j) {
      const int p = ws.near[j];
      const InteractionPoint& b = J.points[p];
      const double r = ws.r[j];
      const AdhesionPotential::Value f{ws.phi[j], ws.dphi[j], ws.d2phi[j]};
      const Eigen::Vector3d u = (a.x - b.x) / r;
      const double ww = a.w * b.w;
      value += ww * a.J * b.J * f.phi;
      I.A[q] += ww * b.J * f.phi;
      J.A[p] += ww * a.J * f.phi;
      I.m.col(q) += (ww * b.J * f.dphi) * u;
      J.m.col(p) -= (ww * a.J * f.dphi) * u;
      if (!second) continue;
      // K-hat = w w J_q J_p (phi'' u u^T + phi'/r (I - u u^T)): even in u, the same for both.
      const double c = ww * a.J * b.J, c1 = c * (f.d2phi - f.dphi / r), c0 = c * f.dphi / r;
      Eigen::Matrix3d Kh = c1 * u * u.transpose();
      Kh.diagonal().array() += c0;
      I.K[q] += Kh;
      J.K[p] += Kh;
      if (!cross) continue;
      ws.Phi(q, p) = ww * f.phi;
      for (int k = 0; k < 3; ++k) {
        ws.Psi[k](q, p) = ww * b.J * f.dphi * u[k];
        ws.Omega[k](q, p) = ww * a.J * f.dphi * u[k];
      }
      for (int i = 0; i < 6; ++i) ws.Khat[i](q, p) = Kh(kl[i][0], kl[i][1]);
    }
  }
  if (!cross) return value;
  const int KI = I.num_controls, KJ = J.num_controls;
  Eigen::MatrixXd& H = *H_IJ;
  if (!any) {  // no point pair within the cut-off: no block (the caller skips it)
    H.resize(0, 0);
    return value;
  }
  H.setZero(3 * KI, 3 * KJ);
  // d2W / dX_I(a, k) dX_J(b, l) = sum_qp [ Phi beta_q(a,k) beta_p(b,l) - w w J_p phi' u_l beta_q(a,k) N_p(b)
  //   + w w J_q phi' u_k N_q(a) beta_p(b,l) - N_q(a) N_p(b) Khat_kl ].
  // Few, larger products: T = Phi B_J - [Psi_l N_J]_l, then H += B_I^T T; U = [N_I^T Omega_k]_k,
  // then H += U B_J; W = [Khat_i N_J]_i, then the (k, l) blocks -= N_I^T W_i.
  ws.T.noalias() = ws.Phi * J.B;
  for (int l = 0; l < 3; ++l) ws.T.middleCols(l * KJ, KJ).noalias() -= ws.Psi[l] * J.N;
  H.noalias() += I.B.transpose() * ws.T;
  ws.U.resize(3 * KI, np);
  for (int k = 0; k < 3; ++k) ws.U.middleRows(k * KI, KI).noalias() = I.N.transpose() * ws.Omega[k];
  H.noalias() += ws.U * J.B;
  ws.T.resize(nq, 6 * KJ);
  for (int i = 0; i < 6; ++i) ws.T.middleCols(i * KJ, KJ).noalias() = ws.Khat[i] * J.N;
  ws.U.noalias() = I.N.transpose() * ws.T;  // KI x 6 KJ
  for (int i = 0; i < 6; ++i) {
    const int k = kl[i][0], l = kl[i][1];
    H.block(k * KI, l * KJ, KI, KJ) -= ws.U.middleCols(i * KJ, KJ);
    if (k != l) H.block(l * KI, k * KJ, KI, KJ) -= ws.U.middleCols(i * KJ, KJ);
  }
  return value;
}

void AdhesionTerm::element_gradient(const InteractionElement& E, Eigen::Ref<Eigen::VectorXd> g) const {
  // dW/dX(a, k) = sum_q A_q beta_q(a, k) + J_q m_q,k N_q(a).
  const int K = E.num_controls, nq = static_cast<int>(E.points.size());
  Eigen::VectorXd Jm(nq);
  g.noalias() += E.B.transpose() * E.A;
  for (int k = 0; k < 3; ++k) {
    for (int q = 0; q < nq; ++q) Jm[q] = E.points[q].J * E.m(k, q);
    g.segment(k * K, K).noalias() += E.N.transpose() * Jm;
  }
}

void AdhesionTerm::element_hessian(const BasisTable& t, int e, const InteractionElement& E,
                                   Eigen::Ref<Eigen::MatrixXd> H) const {
  // sum_q [ A_q d2J_q/dX2 + beta_q(a,k) m_q,l N_q(b) + N_q(a) m_q,k beta_q(b,l) + K_q(k,l) N_q(a) N_q(b) ].
  const int K = E.num_controls, nq = static_cast<int>(E.points.size());
  Eigen::MatrixXd MN(nq, K), KN(nq, K);
  for (int l = 0; l < 3; ++l) {
    MN = E.m.row(l).transpose().asDiagonal() * E.N;  // rows m_q,l N_q
    for (int k = 0; k < 3; ++k) {
      const Eigen::MatrixXd BtMN = E.B.middleCols(k * K, K).transpose() * MN;
      H.block(k * K, l * K, K, K) += BtMN;
      H.block(l * K, k * K, K, K) += BtMN.transpose();
      for (int q = 0; q < nq; ++q) KN.row(q) = E.K[q](k, l) * E.N.row(q);
      H.block(k * K, l * K, K, K).noalias() += E.N.transpose() * KN;
    }
  }
  // d2J_q spread by the tangent rows: (k, l) block += A_q sum_st S_s(a) d2J(3s + k, 3t + l) S_t(b).
  for (int q = 0; q < nq; ++q) {
    const auto S = t.shape_matrix(e, q);
    const Eigen::Matrix<double, 2, Eigen::Dynamic> S12 = S.middleRows<2>(1);
    const Eigen::Matrix<double, 6, 6> D = E.A[q] * E.points[q].d2J;
    for (int k = 0; k < 3; ++k)
      for (int l = 0; l < 3; ++l) {
        Eigen::Matrix2d d;
        d << D(k, l), D(k, 3 + l), D(3 + k, l), D(3 + k, 3 + l);
        H.block(k * K, l * K, K, K).noalias() += S12.transpose() * (d * S12);
      }
  }
}

double AdhesionTerm::pair_value(const BasisTable& tI, int e, const Positions& XI, const BasisTable& tJ, int f,
                                const Positions& XJ) const {
  InteractionElement I, J;
  prepare(tI, e, XI, false, I);
  prepare(tJ, f, XJ, false, J);
  PairWorkspace ws;
  return pair_energy(I, J, ws);
}

PairDerivatives AdhesionTerm::pair_derivatives(const BasisTable& tI, int e, const Positions& XI, const BasisTable& tJ,
                                               int f, const Positions& XJ, bool hessian) const {
  InteractionElement I, J;
  prepare(tI, e, XI, hessian, I);
  prepare(tJ, f, XJ, hessian, J);
  PairWorkspace ws;
  Eigen::MatrixXd H;
  PairDerivatives out;
  out.value = add_pair(I, J, ws, hessian ? &H : nullptr);
  const int KI = I.num_controls, KJ = J.num_controls;
  Eigen::VectorXd gI = Eigen::VectorXd::Zero(3 * KI), gJ = Eigen::VectorXd::Zero(3 * KJ);
  element_gradient(I, gI);
  element_gradient(J, gJ);
  out.grad_I = interleaved(gI, KI);
  out.grad_J = interleaved(gJ, KJ);
  if (!hessian) return out;
  Eigen::MatrixXd HI = Eigen::MatrixXd::Zero(3 * KI, 3 * KI), HJ = Eigen::MatrixXd::Zero(3 * KJ, 3 * KJ);
  element_hessian(tI, e, I, HI);
  element_hessian(tJ, f, J, HJ);
  out.H_II = interleaved(HI, KI, KI);
  out.H_JJ = interleaved(HJ, KJ, KJ);
  out.H_IJ = H.size() ? interleaved(H, KI, KJ) : Eigen::MatrixXd::Zero(3 * KI, 3 * KJ);
  return out;
}

}  // namespace activesurf
