#include "assembly/mechanics_system.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

#include "geometry/surface_integrals.hpp"

namespace activesurf {
namespace {

using ConstMap = Eigen::Map<const Eigen::Matrix3Xd>;

// Couplings of one cell: vertex a couples to every vertex sharing an element patch with it
// (its first three rings), plus the cell pressure.
std::vector<std::vector<int>> cell_rows(const CellModel& m, int offset, int pressure_dof) {
  const int n = m.num_vertices();
  std::vector<std::vector<int>> vertex_adj(n);
  for (int e = 0; e < m.table->num_elements(); ++e) {
    const auto c = m.table->controls(e);
    for (int a : c) vertex_adj[a].insert(vertex_adj[a].end(), c.begin(), c.end());
  }
  std::vector<std::vector<int>> rows(m.num_dofs());
  for (int a = 0; a < n; ++a) {
    auto& adj = vertex_adj[a];
    std::sort(adj.begin(), adj.end());
    adj.erase(std::unique(adj.begin(), adj.end()), adj.end());
    std::vector<int> cols;
    cols.reserve(3 * adj.size() + 1);
    for (int b : adj)
      for (int l = 0; l < 3; ++l) cols.push_back(offset + 3 * b + l);
    if (pressure_dof >= 0) cols.push_back(pressure_dof);
    for (int k = 0; k < 3; ++k) rows[3 * a + k] = cols;
  }
  if (pressure_dof >= 0) {
    auto& prow = rows[3 * n];
    for (int i = 0; i <= 3 * n; ++i) prow.push_back(offset + i);  // includes the (zero) diagonal
  }
  return rows;
}

// Adds the 3x3 vertex blocks of M (rows 3a..3a+2, columns 3b..3b+2) at the dofs
// row_dofs[a], col_dofs[b]: one pattern search per matrix row segment.
void add_vertex_blocks(CsrFiller& J, const std::vector<int>& row_dofs, const std::vector<int>& col_dofs,
                       const Eigen::MatrixXd& M) {
  for (std::size_t a = 0; a < row_dofs.size(); ++a)
    for (int k = 0; k < 3; ++k)
      for (std::size_t b = 0; b < col_dofs.size(); ++b) {
        const auto i = static_cast<Eigen::Index>(3 * a + k), j = static_cast<Eigen::Index>(3 * b);
        const double run[3] = {M(i, j), M(i, j + 1), M(i, j + 2)};
        J.add_run(row_dofs[a] + k, col_dofs[b], run, 3);
      }
}

}  // namespace

MechanicsSystem::MechanicsSystem(std::vector<CellModel> cells, std::optional<AdhesionModel> adhesion)
    : cells_(std::move(cells)), adhesion_(std::move(adhesion)) {
  for (int c = 0; c < num_cells(); ++c) {
    offsets_.push_back(size_);
    size_ += cells_[c].num_dofs();
  }
  if (adhesion_ && static_cast<int>(adhesion_->tables.size()) != num_cells())
    throw std::invalid_argument("AdhesionModel needs one interaction table per cell");
  build_pattern();
}

void MechanicsSystem::build_pattern() {
  std::vector<std::vector<int>> rows;
  for (int c = 0; c < num_cells(); ++c) {
    auto r = cell_rows(cells_[c], offsets_[c], pressure_dof(c));
    for (auto& row : r) rows.push_back(std::move(row));
  }
  // Adhesion couples every control of element e of cell I with every control of element f
  // of cell J, both ways: collected per vertex (first dof of each), then expanded to dofs.
  std::vector<std::vector<int>> partners(size_);
  for (const auto& p : pairs_) {
    const auto cI = adhesion_->tables[p.cell_i]->controls(p.element_i);
    const auto cJ = adhesion_->tables[p.cell_j]->controls(p.element_j);
    for (int a : cI)
      for (int b : cJ) {
        partners[offsets_[p.cell_i] + 3 * a].push_back(offsets_[p.cell_j] + 3 * b);
        partners[offsets_[p.cell_j] + 3 * b].push_back(offsets_[p.cell_i] + 3 * a);
      }
  }
  for (int v = 0; v < size_; ++v) {
    auto& list = partners[v];
    if (list.empty()) continue;
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    for (int k = 0; k < 3; ++k)
      for (int w : list)
        for (int l = 0; l < 3; ++l) rows[v + k].push_back(w + l);
  }
  pattern_ = pattern_from_rows(std::move(rows));
  ++pattern_version_;
}

double MechanicsSystem::contact_margin(const double* y) const {
  if (!adhesion_ || y_at_contacts_.empty()) return 1.0;
  double moved = 0;
  for (int c = 0; c < num_cells(); ++c)
    for (int a = 0; a < cells_[c].num_vertices(); ++a) {
      const int i = offsets_[c] + 3 * a;
      moved = std::max(moved, std::hypot(y[i] - y_at_contacts_[i], y[i + 1] - y_at_contacts_[i + 1],
                                         y[i + 2] - y_at_contacts_[i + 2]));
    }
  return 0.45 * adhesion_->skin - moved;
}

bool MechanicsSystem::update_contacts(const double* y, bool force) {
  if (!adhesion_) return false;
  if (!force && !y_at_contacts_.empty() && contact_margin(y) > 0.05 * adhesion_->skin) return false;
  std::vector<CellSurface> surfaces;
  for (int c = 0; c < num_cells(); ++c)
    surfaces.push_back({adhesion_->tables[c].get(), ConstMap(y + offsets_[c], 3, cells_[c].num_vertices())});
  auto pairs = find_contact_pairs(surfaces, adhesion_->term.potential().cutoff() + adhesion_->skin);
  y_at_contacts_.assign(y, y + size_);
  if (pairs == pairs_) return false;
  const SparsePattern old = pattern_;
  pairs_ = std::move(pairs);
  build_pattern();
  return !(pattern_.row_ptr == old.row_ptr && pattern_.cols == old.cols);
}

void MechanicsSystem::add_adhesion(const double* y, double* F, double alpha, double* values) const {
  if (!adhesion_ || pairs_.empty()) return;
  const bool hessian = values != nullptr;
  // Per element taking part in a pair: its interaction points (computed once), and the sums
  // of its diagonal blocks over all its partners (scattered once).
  struct ElementData {
    InteractionPoints points;
    Eigen::VectorXd grad;
    Eigen::MatrixXd H;
  };
  std::vector<std::unordered_map<int, ElementData>> data(num_cells());
  auto element = [&](int c, int e) -> ElementData& {
    auto [it, inserted] = data[c].try_emplace(e);
    if (inserted) {
      const ConstMap X(y + offsets_[c], 3, cells_[c].num_vertices());
      const int n = 3 * static_cast<int>(adhesion_->tables[c]->controls(e).size());
      it->second.points = adhesion_->term.element_points(*adhesion_->tables[c], e, X, hessian);
      it->second.grad = Eigen::VectorXd::Zero(n);
      if (hessian) it->second.H = Eigen::MatrixXd::Zero(n, n);
    }
    return it->second;
  };
  auto dofs_of = [&](int c, int e) {
    const auto controls = adhesion_->tables[c]->controls(e);
    std::vector<int> d(controls.size());
    for (std::size_t a = 0; a < controls.size(); ++a) d[a] = offsets_[c] + 3 * controls[a];
    return d;
  };
  CsrFiller J(pattern_, values);
  for (const auto& p : pairs_) {
    // Distinct cells: A and B live in different maps, so inserting B cannot move A.
    ElementData& A = element(p.cell_i, p.element_i);
    ElementData& B = element(p.cell_j, p.element_j);
    const PairDerivatives d = adhesion_->term.pair_derivatives(*adhesion_->tables[p.cell_i], p.element_i, A.points,
                                                               *adhesion_->tables[p.cell_j], p.element_j, B.points, hessian);
    A.grad += d.grad_I;
    B.grad += d.grad_J;
    if (!hessian) continue;
    A.H += d.H_II;
    B.H += d.H_JJ;
    if (d.value == 0 && d.H_IJ.isZero(0)) continue;  // beyond the cut-off (within the skin)
    const auto rows_i = dofs_of(p.cell_i, p.element_i), rows_j = dofs_of(p.cell_j, p.element_j);
    add_vertex_blocks(J, rows_i, rows_j, alpha * d.H_IJ);
    add_vertex_blocks(J, rows_j, rows_i, alpha * d.H_IJ.transpose());
  }
  for (int c = 0; c < num_cells(); ++c)
    for (const auto& [e, D] : data[c]) {
      const auto dofs = dofs_of(c, e);
      if (F)
        for (std::size_t a = 0; a < dofs.size(); ++a)
          for (int k = 0; k < 3; ++k) F[dofs[a] + k] += D.grad[3 * a + k];
      if (hessian) add_vertex_blocks(J, dofs, dofs, alpha * D.H);
    }
}

std::vector<double> MechanicsSystem::adhesion_energy_shares(const double* y) const {
  std::vector<double> share(num_cells(), 0.0);
  if (!adhesion_) return share;
  for (const auto& p : pairs_) {
    const double w = adhesion_->term.pair_value(
        *adhesion_->tables[p.cell_i], p.element_i, ConstMap(y + offsets_[p.cell_i], 3, cells_[p.cell_i].num_vertices()),
        *adhesion_->tables[p.cell_j], p.element_j, ConstMap(y + offsets_[p.cell_j], 3, cells_[p.cell_j].num_vertices()));
    share[p.cell_i] += 0.5 * w;
    share[p.cell_j] += 0.5 * w;
  }
  return share;
}

double MechanicsSystem::adhesion_energy(const double* y) const {
  const auto share = adhesion_energy_shares(y);
  return std::accumulate(share.begin(), share.end(), 0.0);
}

std::vector<double> MechanicsSystem::contact_areas(const double* y) const {
  std::vector<double> area = adhesion_energy_shares(y);
  if (!adhesion_) return area;
  const AdhesionPotential& phi = adhesion_->term.potential();
  const double per_area = 2 * std::numbers::pi * phi.zeta(phi.equilibrium_separation());  // < 0
  for (double& a : area) a = 2 * a / per_area;
  return area;
}

int MechanicsSystem::pressure_dof(int c) const {
  return cells_[c].has_pressure_dof() ? offsets_[c] + 3 * cells_[c].num_vertices() : -1;
}

std::vector<double> MechanicsSystem::differential_mask() const {
  std::vector<double> id(size_, 1.0);
  for (int c = 0; c < num_cells(); ++c)
    if (pressure_dof(c) >= 0) id[pressure_dof(c)] = 0.0;
  return id;
}

void MechanicsSystem::residual(double t, const double* y, const double* ydot, double* F) const {
  std::fill(F, F + size_, 0.0);
  for (int c = 0; c < num_cells(); ++c) assemble_cell(c, t, y, ydot, F, 0, 0, nullptr);
  add_adhesion(y, F, 0, nullptr);
}

void MechanicsSystem::matrix(double t, const double* y, const double* ydot, double alpha, double beta,
                             double* values) const {
  std::fill(values, values + pattern_.nnz(), 0.0);
  for (int c = 0; c < num_cells(); ++c) assemble_cell(c, t, y, ydot, nullptr, alpha, beta, values);
  if (alpha != 0) add_adhesion(y, nullptr, alpha, values);
}

void MechanicsSystem::assemble_cell(int c, double t, const double* y, const double* ydot, double* F,
                                    double alpha, double beta, double* values) const {
  const CellModel& m = cells_[c];
  const int off = offsets_[c], n = m.num_vertices(), pdof = pressure_dof(c);
  const ConstMap X(y + off, 3, n), V(ydot + off, 3, n);
  const double P = pdof >= 0 ? y[pdof] : m.pressure.imposed;
  const VolumeTerm volume_term;
  const BasisTable& table = *m.table;
  CsrFiller J(pattern_, values);

  Eigen::VectorXd grad_volume = Eigen::VectorXd::Zero(3 * n);
  double volume = 0;
  for (int e = 0; e < table.num_elements(); ++e) {
    const auto controls = table.controls(e);
    const int K = static_cast<int>(controls.size());
    auto dof = [&](int a) { return off + 3 * controls[a]; };
    if (!values) {
      const auto dT = element_derivatives<false>(m.tension, table, e, X);
      const auto dB = element_derivatives<false>(m.bending, table, e, X);
      const auto dV = element_derivatives<false>(volume_term, table, e, X);
      const auto dR = element_derivatives<false>(m.dissipation, table, e, X, V);
      const Eigen::VectorXd r = dR.gradient.tail(3 * K) + dT.gradient + dB.gradient - P * dV.gradient;
      for (int a = 0; a < K; ++a) {
        for (int k = 0; k < 3; ++k) F[dof(a) + k] += r[3 * a + k];
        grad_volume.segment<3>(3 * controls[a]) += dV.gradient.segment<3>(3 * a);
      }
      volume += dV.value;
      continue;
    }
    const auto dT = element_derivatives<true>(m.tension, table, e, X);
    const auto dB = element_derivatives<true>(m.bending, table, e, X);
    const auto dV = element_derivatives<true>(volume_term, table, e, X);
    const auto dR = element_derivatives<true>(m.dissipation, table, e, X, V);
    const Eigen::MatrixXd block =
        alpha * (dR.hessian.bottomLeftCorner(3 * K, 3 * K) + dT.hessian + dB.hessian - P * dV.hessian) +
        beta * dR.hessian.bottomRightCorner(3 * K, 3 * K);
    std::vector<int> dofs(K);
    for (int a = 0; a < K; ++a) dofs[a] = dof(a);
    add_vertex_blocks(J, dofs, dofs, block);
    for (int a = 0; a < K; ++a) grad_volume.segment<3>(3 * controls[a]) += dV.gradient.segment<3>(3 * a);
    if (pdof < 0) continue;
    // Row of F_P: d(grad V . Xdot)/dX = Hess V . Xdot, d/dXdot = grad V; column: dF_X/dP = -grad V.
    Eigen::VectorXd v_local(3 * K);
    for (int a = 0; a < K; ++a) v_local.segment<3>(3 * a) = V.col(controls[a]);
    const Eigen::VectorXd prow = alpha * (dV.hessian * v_local) + beta * dV.gradient;
    for (int a = 0; a < K; ++a)
      for (int k = 0; k < 3; ++k) {
        J.add(pdof, dof(a) + k, prow[3 * a + k]);
        J.add(dof(a) + k, pdof, -dV.gradient[3 * a + k]);
      }
  }
  if (pdof < 0) return;
  const double tau = m.pressure.tau_volume;
  if (F) {
    const Eigen::Map<const Eigen::VectorXd> v(ydot + off, 3 * n);
    F[pdof] = grad_volume.dot(v) - m.pressure.volume_rate + (volume - m.pressure.V0(t)) / tau;
  } else {
    for (int i = 0; i < 3 * n; ++i) J.add(pdof, off + i, alpha * grad_volume[i] / tau);
  }
}

void MechanicsSystem::set_tension(int c, std::vector<double> gamma_at_points) {
  cells_[c].tension = TensionTerm(*cells_[c].table, std::move(gamma_at_points));
}

double MechanicsSystem::volume(int c, const double* y) const {
  const CellModel& m = cells_[c];
  const ConstMap X(y + offsets_[c], 3, m.num_vertices());
  const VolumeTerm v;
  double sum = 0;
  for (int e = 0; e < m.table->num_elements(); ++e) sum += element_value(v, *m.table, e, X);
  return sum;
}

double MechanicsSystem::energy(int c, const double* y) const {
  const CellModel& m = cells_[c];
  const ConstMap X(y + offsets_[c], 3, m.num_vertices());
  double sum = 0;
  for (int e = 0; e < m.table->num_elements(); ++e)
    sum += element_value(m.tension, *m.table, e, X) + element_value(m.bending, *m.table, e, X);
  return sum;
}

double MechanicsSystem::area(int c, const double* y) const {
  const CellModel& m = cells_[c];
  return measure_surface(*m.table, ConstMap(y + offsets_[c], 3, m.num_vertices())).area;
}

}  // namespace activesurf
