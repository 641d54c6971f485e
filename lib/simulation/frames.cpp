// What the run loop computes at an output time: the frame written, the observables the rest
// criterion compares, the shape speed and the intersection guard. In a distributed run each
// rank computes them for her own cells (and the guard for the cells whose boxes come near
// them); rank 0 gathers the frame, every rank the few numbers a decision needs.
#include <algorithm>

#include "geometry/shape_speed.hpp"
#include "parallel/mpi_check.hpp"
#include "parallel/replicated_state_integrator.hpp"
#include "simulation/simulation.hpp"

namespace activesurf {

namespace {

// A cell's numbers in a frame, in the order they travel to the writing rank.
constexpr int kFrameScalars = 6;  // pressure, volume, area, energy, adhesion energy, contact area

// Concatenates every rank's doubles on rank 0 (all: every rank), rank r's `count` of them
// after those of the ranks before it; `counts` known on the receiving ranks.
std::vector<double> gathered(MPI_Comm comm, const std::vector<double>& mine, const std::vector<int>& counts, bool all) {
  std::vector<int> displacements(counts.size(), 0);
  for (std::size_t r = 1; r < counts.size(); ++r) displacements[r] = displacements[r - 1] + counts[r - 1];
  int rank = 0;
  check_mpi(MPI_Comm_rank(comm, &rank), "MPI_Comm_rank");
  std::vector<double> out(all || rank == 0 ? displacements.back() + counts.back() : 0);
  const int n = static_cast<int>(mine.size());
  if (all)
    check_mpi(MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, out.data(), counts.data(), displacements.data(), MPI_DOUBLE, comm),
              "MPI_Allgatherv (frame observables)");
  else
    check_mpi(MPI_Gatherv(mine.data(), n, MPI_DOUBLE, out.data(), counts.data(), displacements.data(), MPI_DOUBLE, 0, comm),
              "MPI_Gatherv (a frame)");
  return out;
}

}  // namespace

const ReplicatedStateIntegrator* Simulation::replicated() const {
  return dynamic_cast<const ReplicatedStateIntegrator*>(integrator_.get());
}

const DistributedSystem* Simulation::distributed() const {
  const ReplicatedStateIntegrator* r = replicated();
  return r && r->started() ? &r->distributed() : nullptr;
}

std::vector<int> Simulation::frame_cells() const {
  if (const DistributedSystem* d = distributed()) return d->owned_cells();
  std::vector<int> all(cells_.system->num_cells());
  for (int c = 0; c < static_cast<int>(all.size()); ++c) all[c] = c;
  return all;
}

std::vector<Tessellation> Simulation::frame_surfaces(const std::vector<double>& y) {
  std::vector<Tessellation> surfaces(cells_.system->num_cells());
  for (int c : frame_cells()) surfaces[c] = cells_.limit_surface(c, y);
  return surfaces;
}

std::string Simulation::surface_crossings(const std::vector<double>& y, std::vector<Tessellation>& surfaces) {
  share_work_by_owners();
  return cells_.describe(cells_.crossings(y, &surfaces));
}

TrajectoryFrame Simulation::frame_at(double t, const std::vector<double>& y, const std::vector<double>& yp,
                                     const std::vector<Tessellation>& surfaces) {
  const MechanicsSystem& sys = *cells_.system;
  const DistributedSystem* d = distributed();
  const std::vector<int> mine = frame_cells();
  // Adhesion shares of this rank's cells: from the local system (own cells and ghosts, every
  // pair with an own cell in its list) when distributed.
  std::vector<double> shares(sys.num_cells(), 0.0);
  if (d) {
    const std::vector<double> local = local_part(sys, *d, y.data());
    const std::vector<double> s = d->local().adhesion_energy_shares(local.data());
    for (std::size_t k = 0; k < mine.size(); ++k) shares[mine[k]] = s[k];
  } else {
    shares = sys.adhesion_energy_shares(y.data());
  }
  // Per own cell: the scalars, then control positions and velocities, then the limit
  // surface's (the tessellation is linear in the control points: applied to the velocities
  // it gives the velocities of the same limit points).
  std::vector<double> packed, observed;
  for (int c : mine) {
    const int off = sys.first_dof(c), n = sys.cell(c).num_vertices();
    const double pressure = sys.pressure_dof(c) >= 0 ? y[sys.pressure_dof(c)] : sys.cell(c).pressure.imposed;
    const double area = sys.area(c, y.data()), contact = sys.contact_area_of_share(shares[c]);
    const double scalars[kFrameScalars] = {pressure, sys.volume(c, y.data()), area, sys.energy(c, y.data()), shares[c],
                                           contact};
    packed.insert(packed.end(), scalars, scalars + kFrameScalars);
    packed.insert(packed.end(), y.begin() + off, y.begin() + off + 3 * n);
    packed.insert(packed.end(), yp.begin() + off, yp.begin() + off + 3 * n);
    for (const auto& p : surfaces[c].vertices) packed.insert(packed.end(), p.data(), p.data() + 3);
    const Tessellation rate = cells_.tessellator(c).tessellate(Eigen::Map<const Eigen::Matrix3Xd>(yp.data() + off, 3, n));
    for (const auto& v : rate.vertices) packed.insert(packed.end(), v.data(), v.data() + 3);
    observed.insert(observed.end(), {pressure, area, contact});
  }
  // Every cell's place in what rank 0 (the frame) and every rank (the observables) receive:
  // rank by rank, each rank's cells in increasing index. Only the writer needs the frame's
  // counts (and so the other cells' tessellators).
  const int ranks = d ? d->ranks() : 1;
  std::vector<std::vector<int>> by_rank(ranks);
  for (int c = 0; c < sys.num_cells(); ++c) by_rank[d ? d->owner(c) : 0].push_back(c);
  std::vector<int> order, frame_counts(ranks, 0), observed_counts(ranks, 0);
  for (int r = 0; r < ranks; ++r)
    for (int c : by_rank[r]) {
      order.push_back(c);
      if (writes_output())
        frame_counts[r] += kFrameScalars + 6 * sys.cell(c).num_vertices() + 6 * cells_.tessellator(c).num_points();
      observed_counts[r] += 3;
    }
  if (d) {
    packed = gathered(comm_, packed, frame_counts, false);
    observed = gathered(comm_, observed, observed_counts, true);
  }
  current_observables_ = RestObservables{};
  current_observables_.time = t;
  current_observables_.ids.resize(sys.num_cells());
  current_observables_.pressure.resize(sys.num_cells());
  current_observables_.area.resize(sys.num_cells());
  current_observables_.contact_area.resize(sys.num_cells());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const int c = order[k];
    current_observables_.ids[c] = sys.cell_id(c);
    current_observables_.pressure[c] = observed[3 * k];
    current_observables_.area[c] = observed[3 * k + 1];
    current_observables_.contact_area[c] = observed[3 * k + 2];
  }
  TrajectoryFrame f;
  f.time = t;
  if (!writes_output()) return f;
  f.cells.resize(sys.num_cells());
  const double* at = packed.data();
  for (const int c : order) {
    const std::size_t n = 3 * std::size_t(sys.cell(c).num_vertices()), m = 3 * std::size_t(cells_.tessellator(c).num_points());
    CellFrame& cf = f.cells[c];
    cf.id = sys.cell_id(c);
    cf.pressure = at[0], cf.volume = at[1], cf.area = at[2], cf.energy = at[3], cf.adhesion_energy = at[4];
    cf.contact_area = at[5];
    at += kFrameScalars;
    for (std::vector<double>* v : {&cf.positions, &cf.velocities}) {
      v->assign(at, at + n);
      at += n;
    }
    for (std::vector<double>* v : {&cf.surface_positions, &cf.surface_velocities}) {
      v->assign(at, at + m);
      at += m;
    }
    if (const auto it = cells_.remeshed_aspect.find(cf.id); it != cells_.remeshed_aspect.end())
      cf.remeshed_aspect = it->second;
  }
  return f;
}

double Simulation::shape_speed(const std::vector<double>& y, const std::vector<double>& yp) {
  const MechanicsSystem& sys = *cells_.system;
  double fastest = 0;
  for (int c : frame_cells()) {
    const TriangleMesh& mesh = *sys.cell(c).mesh;
    const auto& limit = cells_.limit_matrix(c);
    const int n = sys.cell(c).num_vertices(), off = sys.first_dof(c);
    fastest = std::max(fastest, activesurf::shape_speed(mesh, limit, Eigen::Map<const Eigen::Matrix3Xd>(y.data() + off, 3, n),
                                                        Eigen::Map<const Eigen::Matrix3Xd>(yp.data() + off, 3, n)));
  }
  if (distributed())
    check_mpi(MPI_Allreduce(MPI_IN_PLACE, &fastest, 1, MPI_DOUBLE, MPI_MAX, comm_), "MPI_Allreduce (the shape speed)");
  return fastest;
}

}  // namespace activesurf
