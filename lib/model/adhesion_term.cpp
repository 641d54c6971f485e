#include "model/adhesion_term.hpp"

#include <cmath>
#include <vector>

#include "model/point_variables.hpp"
#include "subdivision/box_spline.hpp"

namespace activesurf {
namespace {

// x, e_1, e_2 of every quadrature point of one element.
struct ElementPoints {
  std::vector<Eigen::Matrix<double, 3, 3>> z;  // columns x, e1, e2
  std::vector<double> w;                        // w_q / 2
};

ElementPoints points_of(const BasisTable& t, int e, const Positions& X) {
  ElementPoints out;
  const auto c = t.controls(e);
  for (int q = 0; q < t.num_points(); ++q) {
    const auto s = t.shape_matrix(e, q);
    Eigen::Matrix<double, 3, 3> z = Eigen::Matrix<double, 3, 3>::Zero();
    for (std::size_t a = 0; a < c.size(); ++a)
      for (int r = 0; r < 3; ++r) z.col(r) += s(r, static_cast<Eigen::Index>(a)) * X.col(c[a]);
    out.z.push_back(z);
    out.w.push_back(0.5 * t.rule().weights[q]);
  }
  return out;
}

// phi(|x_q - x_p|) J_q J_p as a function of the 18 point variables (x, e1, e2 of q, then of p).
template <typename T>
T pair_density(const AdhesionPotential& phi, const std::array<Vec3<T>, 6>& v) {
  using std::sqrt;
  const Vec3<T> d = {v[0][0] - v[3][0], v[0][1] - v[3][1], v[0][2] - v[3][2]};
  const T r = sqrt(dot(d, d));
  const auto value = phi(r.v);
  // phi(r) through its Taylor data at r (exact to second order).
  const T f = apply(r, value.phi, value.dphi, value.d2phi);
  const Vec3<T> mq = cross(v[1], v[2]), mp = cross(v[4], v[5]);
  return f * sqrt(dot(mq, mq)) * sqrt(dot(mp, mp));
}

}  // namespace

double AdhesionTerm::pair_value(const BasisTable& tI, int e, const Positions& XI, const BasisTable& tJ, int f,
                                const Positions& XJ) const {
  const ElementPoints A = points_of(tI, e, XI), B = points_of(tJ, f, XJ);
  double sum = 0;
  for (std::size_t q = 0; q < A.z.size(); ++q)
    for (std::size_t p = 0; p < B.z.size(); ++p) {
      const double r = (A.z[q].col(0) - B.z[p].col(0)).norm();
      if (r >= phi_.cutoff()) continue;
      sum += A.w[q] * B.w[p] * phi_(r).phi * A.z[q].col(1).cross(A.z[q].col(2)).norm() *
             B.z[p].col(1).cross(B.z[p].col(2)).norm();
    }
  return sum;
}

PairDerivatives AdhesionTerm::pair_derivatives(const BasisTable& tI, int e, const Positions& XI, const BasisTable& tJ,
                                               int f, const Positions& XJ, bool hessian) const {
  return hessian ? pair_derivatives_impl<true>(tI, e, XI, tJ, f, XJ) : pair_derivatives_impl<false>(tI, e, XI, tJ, f, XJ);
}

template <bool Hessian>
PairDerivatives AdhesionTerm::pair_derivatives_impl(const BasisTable& tI, int e, const Positions& XI,
                                                    const BasisTable& tJ, int f, const Positions& XJ) const {
  using T = Jet<18, Hessian>;
  constexpr bool hessian = Hessian;
  const ElementPoints A = points_of(tI, e, XI), B = points_of(tJ, f, XJ);
  const auto cI = tI.controls(e), cJ = tJ.controls(f);
  const int KI = static_cast<int>(cI.size()), KJ = static_cast<int>(cJ.size());
  PairDerivatives out;
  out.grad_I = Eigen::VectorXd::Zero(3 * KI);
  out.grad_J = Eigen::VectorXd::Zero(3 * KJ);
  if (hessian) {
    out.H_II = Eigen::MatrixXd::Zero(3 * KI, 3 * KI);
    out.H_IJ = Eigen::MatrixXd::Zero(3 * KI, 3 * KJ);
    out.H_JJ = Eigen::MatrixXd::Zero(3 * KJ, 3 * KJ);
  }
  for (std::size_t q = 0; q < A.z.size(); ++q) {
    const auto sq = tI.shape_matrix(e, static_cast<int>(q));
    for (std::size_t p = 0; p < B.z.size(); ++p) {
      if ((A.z[q].col(0) - B.z[p].col(0)).norm() >= phi_.cutoff()) continue;
      const auto sp = tJ.shape_matrix(f, static_cast<int>(p));
      std::array<Vec3<T>, 6> v;
      for (int s = 0; s < 3; ++s)
        for (int k = 0; k < 3; ++k) {
          v[s][k] = T::variable(A.z[q](k, s), 3 * s + k);
          v[3 + s][k] = T::variable(B.z[p](k, s), 9 + 3 * s + k);
        }
      const T g = pair_density(phi_, v);
      const double w = A.w[q] * B.w[p];
      out.value += w * g.v;
      for (int s = 0; s < 3; ++s) {
        for (int a = 0; a < KI; ++a) out.grad_I.segment<3>(3 * a) += w * sq(s, a) * g.g.template segment<3>(3 * s);
        for (int b = 0; b < KJ; ++b) out.grad_J.segment<3>(3 * b) += w * sp(s, b) * g.g.template segment<3>(9 + 3 * s);
      }
      if constexpr (!hessian) continue;
      else
      for (int s = 0; s < 3; ++s)
        for (int t = 0; t < 3; ++t) {
          const Eigen::Matrix3d hqq = w * g.h.template block<3, 3>(3 * s, 3 * t);
          const Eigen::Matrix3d hqp = w * g.h.template block<3, 3>(3 * s, 9 + 3 * t);
          const Eigen::Matrix3d hpp = w * g.h.template block<3, 3>(9 + 3 * s, 9 + 3 * t);
          for (int a = 0; a < KI; ++a) {
            for (int b = 0; b < KI; ++b) out.H_II.block<3, 3>(3 * a, 3 * b) += sq(s, a) * sq(t, b) * hqq;
            for (int b = 0; b < KJ; ++b) out.H_IJ.block<3, 3>(3 * a, 3 * b) += sq(s, a) * sp(t, b) * hqp;
          }
          for (int a = 0; a < KJ; ++a)
            for (int b = 0; b < KJ; ++b) out.H_JJ.block<3, 3>(3 * a, 3 * b) += sp(s, a) * sp(t, b) * hpp;
        }
    }
  }
  return out;
}

}  // namespace activesurf
