#include "assembly/cell_operator.hpp"

#include <stdexcept>

namespace activesurf {
std::vector<const PointTerm*> energy_terms(const CellModel& model) {
  std::vector<const PointTerm*> terms = {&model.tension};
  if (model.bending.kappa() > 0) terms.push_back(&model.bending);
  for (const auto& term : model.extra_terms) terms.push_back(term.get());
  return terms;
}

CellOperator::CellOperator(const CellModel& model, const CellPattern& pattern)
    : model_(model), pattern_(pattern), terms_(energy_terms(model)) {
  if (pattern.num_vertices() != model.num_vertices() || pattern.has_pressure() != model.has_pressure_dof())
    throw std::invalid_argument("CellOperator: the cell pattern does not belong to this cell");
}

void CellOperator::evaluate(const CellRequest& r) const {
  if (!r.dissipation) throw std::invalid_argument("CellOperator: no dissipation term given");
  if (!r.step_form && !r.ydot) throw std::invalid_argument("CellOperator: the rate form needs the velocities");
  const int n = model_.num_vertices();
  const bool pdof = model_.has_pressure_dof();
  const double P = pdof ? r.y[3 * n] : model_.pressure.imposed;
  if (r.F) std::fill(r.F, r.F + model_.num_dofs(), 0.0);
  std::vector<double> prow, pcol;
  if (r.block && pdof) {
    prow.assign(3 * n, 0.0);
    pcol.assign(3 * n, 0.0);
  }
  double volume = 0, volume_rate = 0;  // V and dV/dX . Xdot
  const BasisTable& table = *model_.table;
  for (int e = 0; e < table.num_elements(); ++e) {
    const std::size_t K = table.controls(e).size();
    if (K == 12)
      element<12>(e, r, P, prow.data(), pcol.data(), volume, volume_rate);
    else if (K == 11)
      element<11>(e, r, P, prow.data(), pcol.data(), volume, volume_rate);
    else
      element<Eigen::Dynamic>(e, r, P, prow.data(), pcol.data(), volume, volume_rate);
  }
  if (!pdof) return;
  const PressureControl& pc = model_.pressure;
  if (r.F)
    r.F[3 * n] = r.step_form ? volume - pc.V0(r.t)
                             : volume_rate - pc.volume_rate + (volume - pc.V0(r.t)) / pc.tau_volume;
  if (r.block)
    for (int i = 0; i < 3 * n; ++i) {
      r.block[pattern_.pressure_row(i)] += prow[i];
      r.block[pattern_.pressure_column(i)] += pcol[i];
    }
}

template <int KC>
void CellOperator::element(int e, const CellRequest& r, double P, double* pressure_row, double* pressure_column,
                           double& volume, double& volume_rate) const {
  const BasisTable& table = *model_.table;
  const auto controls = table.controls(e);
  const int K = static_cast<int>(controls.size());
  const bool hessian = r.block != nullptr;
  const bool pdof = model_.has_pressure_dof();
  const double tau = model_.pressure.tau_volume;

  Eigen::Matrix<double, 3, KC> Xe(3, K), Ve(3, K);
  for (int a = 0; a < K; ++a) {
    Xe.col(a) = Eigen::Map<const Eigen::Vector3d>(r.y + 3 * controls[a]);
    if (r.ydot) Ve.col(a) = Eigen::Map<const Eigen::Vector3d>(r.ydot + 3 * controls[a]);
  }
  if (!r.ydot) Ve.setZero();
  Eigen::Matrix<double, KC, 3> res = Eigen::Matrix<double, KC, 3>::Zero(K, 3);
  Eigen::Matrix<double, KC, 3> prow = Eigen::Matrix<double, KC, 3>::Zero(K, 3), pcol = prow;
  std::array<Eigen::Matrix<double, KC, KC>, 9> J;
  if (hessian)
    for (auto& m : J) m.setZero(K, K);

  const bool energies = r.F != nullptr || r.alpha != 0;
  PointSums sums;
  sums.hessian = hessian;
  sums.alpha = r.alpha;
  sums.beta = r.beta;
  PointVariables<double> z;
  for (int q = 0; q < table.num_points(); ++q) {
    const Eigen::Map<const Eigen::Matrix<double, 6, KC>> S(table.shape(e, q), 6, K);
    const double w = 0.5 * table.rule().weights[q];
    const Eigen::Matrix<double, 3, 6> Z = Xe * S.transpose();               // x, e_1, e_2, d_i e_j
    const Eigen::Matrix3d Zv = Ve * S.template topRows<3>().transpose();    // v, d_1 v, d_2 v
    for (int k = 0; k < 3; ++k) {
      for (int s = 0; s < 6; ++s) z.slot[s][k] = Z(k, s);
      for (int s = 0; s < 3; ++s) z.slot[6 + s][k] = Zv(k, s);
    }
    sums.clear();
    // The energies depend on positions only: a velocity matrix (alpha = 0) without a
    // residual needs none of them (the distributed IDA assembles dF/dXdot apart).
    if (energies)
      for (const PointTerm* term : terms_) term->add_point(z, e, q, w, sums);
    r.dissipation->add_point(z, e, q, w, sums);

    // Volume (1/3) x . (e_1 x e_2) and its pressure: gradient columns per slot x, e_1, e_2.
    const Eigen::Vector3d x = Z.col(0), e1 = Z.col(1), e2 = Z.col(2);
    Eigen::Matrix3d gV;
    gV.col(0) = e1.cross(e2) / 3;
    gV.col(1) = e2.cross(x) / 3;
    gV.col(2) = x.cross(e1) / 3;
    volume += w * x.dot(e1.cross(e2)) / 3;
    volume_rate += w * (gV.col(0).dot(Zv.col(0)) + gV.col(1).dot(Zv.col(1)) + gV.col(2).dot(Zv.col(2)));
    for (int s = 0; s < 3; ++s)
      for (int k = 0; k < 3; ++k) sums.g[PointSums::index(k, s)] -= w * P * gV(k, s);
    if (hessian) {
      // d2V: blocks (x, e_1) = [e_1]x / 3 ... from d2(a . b x c); scaled by -alpha w P.
      const double c = -r.alpha * w * P / 3;
      const Eigen::Matrix3d cx = cross_matrix(x), c1 = cross_matrix(e1), c2 = cross_matrix(e2);
      const std::array<std::array<const Eigen::Matrix3d*, 3>, 3> blocks = {
          {{nullptr, &c2, &c1}, {&c2, nullptr, &cx}, {&c1, &cx, nullptr}}};
      const double sign[3][3] = {{0, -1, 1}, {1, 0, -1}, {-1, 1, 0}};
      for (int s = 0; s < 3; ++s)
        for (int t = 0; t < 3; ++t) {
          if (s == t) continue;
          for (int k = 0; k < 3; ++k)
            for (int l = 0; l < 3; ++l) sums.H(PointSums::index(k, s), PointSums::index(l, t)) += c * sign[s][t] * (*blocks[s][t])(k, l);
        }
      if (pdof) {
        // Pressure column -dV/dX; row alpha (d2V . Xdot + dV/dX / tau) + beta dV/dX (rate
        // form) or alpha dV/dX (step form), all as point vectors spread below.
        Eigen::Matrix3d row;
        if (r.step_form) {
          row = r.alpha * gV;
        } else {
          Eigen::Matrix3d hv;  // d2V . (v, d_1 v, d_2 v)
          hv.col(0) = (e1.cross(Zv.col(2)) - e2.cross(Zv.col(1))) / 3;
          hv.col(1) = (e2.cross(Zv.col(0)) - x.cross(Zv.col(2))) / 3;
          hv.col(2) = (x.cross(Zv.col(1)) - e1.cross(Zv.col(0))) / 3;
          row = r.alpha * (hv + gV / tau) + r.beta * gV;
        }
        prow.noalias() += w * S.template topRows<3>().transpose() * row.transpose();
        pcol.noalias() -= w * S.template topRows<3>().transpose() * gV.transpose();
      }
    }
    // Spread: residual (a, k) += sum_r S(r, a) g(6 k + r); blocks (k, l) += S^T H_kl S.
    res.noalias() += S.transpose() * Eigen::Map<const Eigen::Matrix<double, 6, 3>>(sums.g.data());
    if (hessian)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) {
          const Eigen::Matrix<double, 6, KC> HS = sums.H.template block<6, 6>(6 * k, 6 * l) * S;
          J[3 * k + l].noalias() += S.transpose() * HS;
        }
  }
  if (r.F)
    for (int a = 0; a < K; ++a)
      for (int k = 0; k < 3; ++k) r.F[3 * controls[a] + k] += res(a, k);
  if (!hessian) return;
  for (int i = 0; i < K; ++i)
    for (int k = 0; k < 3; ++k) {
      const int row = 3 * controls[i] + k;
      double* out = r.block + pattern_.row_start(row);
      for (int j = 0; j < K; ++j) {
        double* o = out + pattern_.slot(e, i, j);
        o[0] += J[3 * k](i, j);
        o[1] += J[3 * k + 1](i, j);
        o[2] += J[3 * k + 2](i, j);
      }
      if (pdof) {
        pressure_row[row] += prow(i, k);
        pressure_column[row] += pcol(i, k);
      }
    }
}

double CellOperator::energy(const double* y) const {
  const BasisTable& table = *model_.table;
  const Eigen::Map<const Eigen::Matrix3Xd> X(y, 3, model_.num_vertices());
  PointVariables<double> z;
  double sum = 0;
  for (int e = 0; e < table.num_elements(); ++e) {
    const auto controls = table.controls(e);
    for (int q = 0; q < table.num_points(); ++q) {
      const auto S = table.shape_matrix(e, q);
      Eigen::Matrix<double, 3, 6> Z = Eigen::Matrix<double, 3, 6>::Zero();
      for (std::size_t a = 0; a < controls.size(); ++a)
        Z += X.col(controls[a]) * S.col(static_cast<Eigen::Index>(a)).transpose();
      for (int k = 0; k < 3; ++k)
        for (int s = 0; s < 6; ++s) z.slot[s][k] = Z(k, s);
      for (const PointTerm* term : terms_) sum += 0.5 * table.rule().weights[q] * term->point_value(z, e, q);
    }
  }
  return sum;
}

}  // namespace activesurf
