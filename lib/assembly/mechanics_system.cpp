#include "assembly/mechanics_system.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

#include "assembly/cell_operator.hpp"
#include "geometry/self_contact_search.hpp"
#include "geometry/surface_integrals.hpp"

namespace activesurf {
namespace {
using ConstMap = Eigen::Map<const Eigen::Matrix3Xd>;
}  // namespace

// Buffers reused between evaluations, so an evaluation allocates nothing once sizes settle.
struct MechanicsSystem::Workspace {
  BlockValues blocks;
  int blocks_version = -1;
  // Adhesion: the elements of each cell that take part in a contact, their interaction data,
  // and for every contact pair the positions of its two elements in those lists.
  std::vector<std::vector<int>> involved;
  std::vector<std::pair<int, int>> pair_slots;
  std::vector<int> pair_coupling;  // coupling block of each pair
  std::vector<std::vector<InteractionElement>> elements;
  // The state (and pattern) those elements' geometry, with second derivatives, was computed
  // for: IDA asks for the Jacobian at the state of the residual it just evaluated, and the
  // Jacobian then reuses the interaction points instead of computing them again.
  std::vector<double> geometry_state;
  int geometry_pattern = -1;
  PairWorkspace pair;
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
};

MechanicsSystem::MechanicsSystem(std::optional<AdhesionModel> adhesion)
    : adhesion_(std::move(adhesion)), work_(std::make_unique<Workspace>()) {
  rebuild_layout();
}

MechanicsSystem::MechanicsSystem(std::vector<CellModel> cells, std::optional<AdhesionModel> adhesion)
    : MechanicsSystem(std::move(adhesion)) {
  for (auto& c : cells) add_cell(std::move(c));
}

MechanicsSystem::~MechanicsSystem() = default;

CellId MechanicsSystem::add_cell(CellModel model, CellId id) {
  if (id < 0) id = next_id_;
  if (id < next_id_)
    throw std::invalid_argument("cell id " + std::to_string(id) + " was handed out before (ids are never reused; the next free one is " +
                                std::to_string(next_id_) + ")");
  auto entry = make_entry(std::move(model));
  next_id_ = id + 1;
  cells_.push_back(std::move(entry));
  layout_.ids.push_back(id);
  rebuild_layout();
  return id;
}

void MechanicsSystem::replace_cell(CellId id, CellModel model) {
  const int c = layout_.index_of(id);
  cells_[c] = make_entry(std::move(model));
  rebuild_layout();
}

std::unique_ptr<MechanicsSystem::CellEntry> MechanicsSystem::make_entry(CellModel model) {
  if (!model.mesh || !model.table) throw std::invalid_argument("add_cell: the cell has no mesh or basis table");
  auto entry = std::make_unique<CellEntry>(CellEntry{std::move(model), nullptr, nullptr});
  const TriangleMesh* mesh = entry->model.mesh.get();
  auto& pattern = pattern_cache_[{mesh, entry->model.has_pressure_dof()}];
  if (!pattern) pattern = std::make_shared<const CellPattern>(*entry->model.table, entry->model.has_pressure_dof());
  entry->pattern = pattern;
  if (adhesion_) {
    auto& table = table_cache_[mesh];
    if (!table) table = std::make_shared<const BasisTable>(*entry->model.mesh, adhesion_->rule);
    entry->interaction_table = table;
  }
  return entry;
}

void MechanicsSystem::remove_cell(CellId id) {
  const int c = layout_.index_of(id);
  cells_.erase(cells_.begin() + c);
  layout_.ids.erase(layout_.ids.begin() + c);
  rebuild_layout();
}

void MechanicsSystem::rebuild_layout() {
  layout_.offsets.assign(1, 0);
  layout_.pressure_dofs.clear();
  for (const auto& c : cells_) {
    const int first = layout_.offsets.back();
    layout_.pressure_dofs.push_back(c->model.has_pressure_dof() ? first + 3 * c->model.num_vertices() : -1);
    layout_.offsets.push_back(first + c->model.num_dofs());
  }
  ++layout_.epoch;
  evaluated_ = -1;  // other cells: no ghosts until set_evaluated_cells says so again
  // Drop cached patterns and tables no cell uses any more (their meshes may be freed, and a
  // new mesh could take the same address).
  std::erase_if(pattern_cache_, [&](const auto& kv) {
    return std::none_of(cells_.begin(), cells_.end(), [&](const auto& c) { return c->pattern == kv.second; });
  });
  std::erase_if(table_cache_, [&](const auto& kv) {
    return std::none_of(cells_.begin(), cells_.end(), [&](const auto& c) { return c->interaction_table == kv.second; });
  });
  pairs_.clear();
  y_at_contacts_.clear();
  build_pattern();
}

std::shared_ptr<const BlockPattern> MechanicsSystem::block_pattern() const {
  if (!blocks_) {
    std::vector<std::shared_ptr<const CellPattern>> patterns;
    for (const auto& c : cells_) patterns.push_back(c->pattern);
    blocks_ = std::make_shared<const BlockPattern>(layout_, std::move(patterns), couplings_);
  }
  return blocks_;
}

void MechanicsSystem::build_pattern() {
  // Group the contact pairs by cell pair: one coupling block each.
  Workspace& w = *work_;
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> groups;
  for (const auto& p : pairs_) groups[{p.cell_i, p.cell_j}].push_back({p.element_i, p.element_j});
  std::vector<CouplingBlock> couplings;
  std::map<std::pair<int, int>, int> coupling_of;
  for (const auto& [cells, element_pairs] : groups) {
    const auto [ci, cj] = cells;
    coupling_of[cells] = static_cast<int>(couplings.size());
    if (ci == cj)
      couplings.push_back(self_coupling_of_element_pairs(ci, *cells_[ci]->pattern, *cells_[ci]->interaction_table,
                                                         element_pairs));
    else
      couplings.push_back(coupling_of_element_pairs(ci, *cells_[ci]->pattern, cj, *cells_[cj]->pattern,
                                                    *cells_[cj]->interaction_table, element_pairs));
  }
  w.pair_coupling.clear();
  for (const auto& p : pairs_) w.pair_coupling.push_back(coupling_of.at({p.cell_i, p.cell_j}));
  // New contact pairs often couple the same vertices (pairs entering and leaving within the
  // skin): then the pattern, and every matrix and solver built for it, stays.
  if (couplings_epoch_ != layout_.epoch || couplings != couplings_) {
    couplings_ = std::move(couplings);
    couplings_epoch_ = layout_.epoch;
    blocks_.reset();
    ++pattern_version_;
  }

  // Elements taking part in contacts, and each pair's two positions in those lists.
  w.involved.assign(num_cells(), {});
  for (const auto& p : pairs_) {
    w.involved[p.cell_i].push_back(p.element_i);
    w.involved[p.cell_j].push_back(p.element_j);
  }
  for (auto& list : w.involved) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  auto slot = [&](int c, int e) {
    const auto& l = w.involved[c];
    return static_cast<int>(std::lower_bound(l.begin(), l.end(), e) - l.begin());
  };
  w.pair_slots.clear();
  for (const auto& p : pairs_) w.pair_slots.push_back({slot(p.cell_i, p.element_i), slot(p.cell_j, p.element_j)});
  w.elements.resize(num_cells());
  for (int c = 0; c < num_cells(); ++c) w.elements[c].resize(w.involved[c].size());
}

std::vector<double> MechanicsSystem::differential_mask() const {
  std::vector<double> id(size(), 1.0);
  for (int c = 0; c < num_cells(); ++c)
    if (pressure_dof(c) >= 0) id[pressure_dof(c)] = 0.0;
  return id;
}

double MechanicsSystem::contact_allowance() const { return adhesion_ ? 0.45 * adhesion_->skin : 1.0; }

double MechanicsSystem::moved_since_contacts(int c, const double* x) const {
  if (!adhesion_ || y_at_contacts_.empty()) return 0;
  const double* before = y_at_contacts_.data() + first_dof(c);
  double moved = 0;
  for (int i = 0; i < 3 * cell(c).num_vertices(); i += 3)
    moved = std::max(moved, std::hypot(x[i] - before[i], x[i + 1] - before[i + 1], x[i + 2] - before[i + 2]));
  return moved;
}

CellEventFunction MechanicsSystem::contact_event_function() const {
  return {contact_allowance(), [this](int c, const double* x) { return moved_since_contacts(c, x); }};
}

double MechanicsSystem::contact_margin(const double* y) const {
  if (!adhesion_ || y_at_contacts_.empty()) return 1.0;
  double moved = 0;
  for (int c = 0; c < num_cells(); ++c) moved = std::max(moved, moved_since_contacts(c, y + first_dof(c)));
  return contact_allowance() - moved;
}

bool MechanicsSystem::update_contacts(const double* y, bool force) {
  if (!adhesion_) return false;
  const bool fresh = y_at_contacts_.size() != static_cast<std::size_t>(size());
  if (!force && !fresh && contact_margin(y) > 0.05 * adhesion_->skin) return false;
  std::vector<CellSurface> surfaces;
  for (int c = 0; c < num_cells(); ++c)
    surfaces.push_back({cells_[c]->interaction_table.get(), ConstMap(y + first_dof(c), 3, cell(c).num_vertices())});
  auto pairs = find_contact_pairs(surfaces, adhesion_->term.potential().cutoff() + adhesion_->skin);
  const int evaluated = evaluated_cells();
  std::erase_if(pairs, [&](const ElementPair& p) { return p.cell_i >= evaluated && p.cell_j >= evaluated; });
  if (adhesion_->self_repulsion) {
    const double radius = adhesion_->self_repulsion->potential().cutoff() + adhesion_->skin;
    for (int c = 0; c < evaluated; ++c) {
      const auto own = find_self_contact_pairs(c, surfaces[c], *cell(c).mesh, radius, adhesion_->self_exclusion());
      pairs.insert(pairs.end(), own.begin(), own.end());
    }
    std::sort(pairs.begin(), pairs.end());
  }
  y_at_contacts_.assign(y, y + size());
  ++contact_builds_;
  if (pairs == pairs_) return false;
  const int version = pattern_version_;
  pairs_ = std::move(pairs);
  build_pattern();
  return pattern_version_ != version;
}

void MechanicsSystem::prepare_interaction_elements(const double* y, bool curvature_sums) const {
  Workspace& w = *work_;
  const bool same_state = w.geometry_pattern == pattern_version_ && w.geometry_state.size() == std::size_t(size()) &&
                          std::equal(y, y + size(), w.geometry_state.begin());
  for (int c = 0; c < num_cells(); ++c) {
    const ConstMap X(y + first_dof(c), 3, cell(c).num_vertices());
    for (std::size_t i = 0; i < w.involved[c].size(); ++i) {
      InteractionElement& E = w.elements[c][i];
      if (same_state) AdhesionTerm::clear_sums(E, curvature_sums);
      else adhesion_->term.prepare(*cells_[c]->interaction_table, w.involved[c][i], X, true, E);
      if (!curvature_sums) E.K.clear();
    }
  }
  if (!same_state) {
    w.geometry_state.assign(y, y + size());
    w.geometry_pattern = pattern_version_;
  }
}

void MechanicsSystem::add_adhesion(const double* y, double* F, double alpha, BlockValues* blocks) const {
  if (!adhesion_ || pairs_.empty()) return;
  Workspace& w = *work_;
  const AdhesionTerm& term = adhesion_->term;
  const bool hessian = blocks != nullptr && alpha != 0;
  if (!hessian && !F) return;  // a velocity matrix: adhesion depends on positions only
  prepare_interaction_elements(y, hessian);
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const ElementPair& p = pairs_[k];
    InteractionElement& A = w.elements[p.cell_i][w.pair_slots[k].first];
    InteractionElement& B = w.elements[p.cell_j][w.pair_slots[k].second];
    // Both terms add to the same partner sums: the element gradient and Hessian below are
    // linear in them, so they serve adhesion and self-repulsion at once.
    const bool self = p.cell_i == p.cell_j;
    const AdhesionTerm& pair_term = self ? *adhesion_->self_repulsion : term;
    if (!hessian) {
      pair_term.add_pair(A, B, w.pair, nullptr);
      continue;
    }
    pair_term.add_pair(A, B, w.pair, &w.H);
    if (w.H.size() == 0) continue;  // beyond the cut-off (within the skin)
    const CouplingBlock& cb = couplings_[w.pair_coupling[k]];
    double* v = blocks->couplings[w.pair_coupling[k]].data();
    const auto cI = cells_[p.cell_i]->interaction_table->controls(p.element_i);
    const auto cJ = cells_[p.cell_j]->interaction_table->controls(p.element_j);
    const int KI = static_cast<int>(cI.size()), KJ = static_cast<int>(cJ.size());
    if (self) {
      add_self_coupling(p.cell_i, cI, cJ, alpha, cb, v, blocks->cells[p.cell_i].data());
      continue;
    }
    for (int i = 0; i < KI; ++i)
      for (int j = 0; j < KJ; ++j) {
        double* o = v + 9 * cb.find(cI[i], cJ[j]);
        for (int kk = 0; kk < 3; ++kk)
          for (int l = 0; l < 3; ++l) o[3 * kk + l] += alpha * w.H(kk * KI + i, l * KJ + j);
      }
  }
  for (int c = 0; c < evaluated_cells(); ++c) {
    const CellPattern& pat = *cells_[c]->pattern;
    const BasisTable& table = *cells_[c]->interaction_table;
    for (std::size_t i = 0; i < w.involved[c].size(); ++i) {
      const int e = w.involved[c][i];
      const InteractionElement& E = w.elements[c][i];
      const auto controls = table.controls(e);
      const int K = E.num_controls;
      if (F) {
        w.g.setZero(3 * K);
        term.element_gradient(E, w.g);
        for (int a = 0; a < K; ++a)
          for (int k = 0; k < 3; ++k) F[first_dof(c) + 3 * controls[a] + k] += w.g[k * K + a];
      }
      if (!hessian) continue;
      w.H.setZero(3 * K, 3 * K);
      term.element_hessian(table, e, E, w.H);
      double* block = blocks->cells[c].data();
      for (int a = 0; a < K; ++a)
        for (int k = 0; k < 3; ++k) {
          double* row = block + pat.row_start(3 * controls[a] + k);
          for (int b = 0; b < K; ++b) {
            double* o = row + pat.slot(e, a, b);
            for (int l = 0; l < 3; ++l) o[l] += alpha * w.H(k * K + a, l * K + b);
          }
        }
    }
  }
}

void MechanicsSystem::add_self_coupling(int c, std::span<const int> cI, std::span<const int> cJ, double alpha,
                                        const CouplingBlock& cb, double* coupling, double* own) const {
  // The pair block H (in work_->H) at (a, b) and its transpose at (b, a): in the
  // self-coupling block, or in the cell's own block where that holds the vertex pair.
  const Eigen::MatrixXd& H = work_->H;
  const SparsePattern& pat = cells_[c]->pattern->pattern();
  const int KI = static_cast<int>(cI.size()), KJ = static_cast<int>(cJ.size());
  auto add = [&](int a, int b, bool transposed, int i, int j) {
    auto value = [&](int k, int l) { return alpha * (transposed ? H(l * KI + i, k * KJ + j) : H(k * KI + i, l * KJ + j)); };
    if (const int e = cb.find(a, b); e >= 0) {
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) coupling[9 * e + 3 * k + l] += value(k, l);
      return;
    }
    for (int k = 0; k < 3; ++k) {
      const sunindextype start = pat.find(3 * a + k, 3 * b);
      for (int l = 0; l < 3; ++l) own[start + l] += value(k, l);
    }
  };
  for (int i = 0; i < KI; ++i)
    for (int j = 0; j < KJ; ++j) {
      add(cI[i], cJ[j], false, i, j);
      add(cJ[j], cI[i], true, i, j);
    }
}

void MechanicsSystem::assemble(double t, const double* y, const double* ydot,
                               const std::vector<IncrementalDissipation>* phi, double* F, double alpha, double beta,
                               double* values) const {
  Workspace& w = *work_;
  BlockValues* blocks = nullptr;
  if (values) {
    if (w.blocks_version != pattern_version_) {
      w.blocks = block_pattern()->make_values();
      w.blocks_version = pattern_version_;
    } else {
      for (auto& v : w.blocks.cells) std::fill(v.begin(), v.end(), 0.0);
      for (auto& v : w.blocks.couplings) std::fill(v.begin(), v.end(), 0.0);
    }
    blocks = &w.blocks;
  }
  // Cells not evaluated (a distributed rank's ghosts) need none.
  if (phi && static_cast<int>(phi->size()) < evaluated_cells())
    throw std::invalid_argument("step evaluation: one incremental dissipation per evaluated cell is required");
  for (int c = 0; c < evaluated_cells(); ++c) {
    const CellModel& m = cell(c);
    const int off = first_dof(c);
    CellRequest r;
    r.t = t;
    r.y = y + off;
    r.ydot = ydot ? ydot + off : nullptr;
    r.dissipation = phi ? static_cast<const PointTerm*>(&(*phi)[c]) : &m.dissipation;
    r.step_form = phi != nullptr;
    r.F = F ? F + off : nullptr;
    r.block = blocks ? blocks->cells[c].data() : nullptr;
    r.alpha = alpha;
    r.beta = beta;
    CellOperator(m, *cells_[c]->pattern).evaluate(r);
  }
  add_adhesion(y, F, alpha, blocks);
  if (values) block_pattern()->scatter(*blocks, values);
}

void MechanicsSystem::residual(double t, const double* y, const double* ydot, double* F) const {
  assemble(t, y, ydot, nullptr, F, 0, 0, nullptr);
}

void MechanicsSystem::matrix(double t, const double* y, const double* ydot, double alpha, double beta,
                             double* values) const {
  assemble(t, y, ydot, nullptr, nullptr, alpha, beta, values);
}

void MechanicsSystem::step_residual(double t, const double* u, const std::vector<IncrementalDissipation>& phi,
                                    double* G) const {
  assemble(t, u, nullptr, &phi, G, 0, 0, nullptr);
}

void MechanicsSystem::step_matrix(double t, const double* u, const std::vector<IncrementalDissipation>& phi,
                                  double* values) const {
  assemble(t, u, nullptr, &phi, nullptr, 1, 0, values);
}

std::vector<double> MechanicsSystem::adhesion_energy_shares(const double* y) const {
  std::vector<double> share(num_cells(), 0.0);
  if (!adhesion_) return share;
  Workspace& w = *work_;
  prepare_interaction_elements(y, false);
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const ElementPair& p = pairs_[k];
    if (p.cell_i == p.cell_j) continue;
    const double e = adhesion_->term.pair_energy(w.elements[p.cell_i][w.pair_slots[k].first],
                                                 w.elements[p.cell_j][w.pair_slots[k].second], w.pair);
    share[p.cell_i] += 0.5 * e;
    share[p.cell_j] += 0.5 * e;
  }
  return share;
}

double MechanicsSystem::self_repulsion_energy(const double* y) const {
  if (!adhesion_ || !adhesion_->self_repulsion) return 0;
  Workspace& w = *work_;
  prepare_interaction_elements(y, false);
  double sum = 0;
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const ElementPair& p = pairs_[k];
    if (p.cell_i != p.cell_j) continue;
    sum += adhesion_->self_repulsion->pair_energy(w.elements[p.cell_i][w.pair_slots[k].first],
                                                  w.elements[p.cell_j][w.pair_slots[k].second], w.pair);
  }
  return sum;
}

double MechanicsSystem::adhesion_energy(const double* y) const {
  const auto share = adhesion_energy_shares(y);
  return std::accumulate(share.begin(), share.end(), 0.0);
}

double MechanicsSystem::contact_area_of_share(double share) const {
  if (!adhesion_) return 0;
  const AdhesionPotential& phi = adhesion_->term.potential();
  const double per_area = 2 * std::numbers::pi * phi.zeta(phi.equilibrium_separation());  // < 0
  return 2 * share / per_area;
}

void MechanicsSystem::set_evaluated_cells(int evaluated) {
  if (evaluated < 0 || evaluated > num_cells())
    throw std::invalid_argument("set_evaluated_cells: " + std::to_string(evaluated) + " is not in [0, " +
                                std::to_string(num_cells()) + "]");
  evaluated_ = evaluated;
  y_at_contacts_.clear();  // the next update_contacts searches again
}

void MechanicsSystem::set_tension(int c, std::vector<double> gamma_at_points) {
  CellModel& m = cells_[c]->model;
  m.tension = TensionTerm(*m.table, std::move(gamma_at_points));
}

double MechanicsSystem::volume(int c, const double* y) const {
  const CellModel& m = cell(c);
  return measure_surface(*m.table, ConstMap(y + first_dof(c), 3, m.num_vertices())).volume;
}

double MechanicsSystem::energy(int c, const double* y) const {
  return CellOperator(cell(c), *cells_[c]->pattern).energy(y + first_dof(c));
}

double MechanicsSystem::area(int c, const double* y) const {
  const CellModel& m = cell(c);
  return measure_surface(*m.table, ConstMap(y + first_dof(c), 3, m.num_vertices())).area;
}

}  // namespace activesurf
