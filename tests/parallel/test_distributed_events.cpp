// The events' per-cell work in a distributed run (OwnersCompute): each cell's owner computes
// her remesh, reparametrisation or division, and every rank ends with the population the
// serial event makes — bit for bit, since the owner runs the serial code and the others
// receive its numbers; and the intersection guard, each rank searching her own cells. Run on
// 1, 2 and 3 ranks.
#include <gtest/gtest.h>
#include <mpi.h>

#include <fstream>
#include <stdexcept>

#include "events/division_event.hpp"
#include "events/remeshing_event.hpp"
#include "events/reparametrisation_event.hpp"
#include "simulation/founding_population.hpp"
#include "simulation/owners_compute.hpp"

using namespace activesurf;

namespace {

int rank_of_this() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}
int ranks() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

// Four stretched level-2 cells (worst aspect ratio ~3.5, far apart), dividing every 2 tau.
Scenario four_spheroids() {
  const std::string path = ::testing::TempDir() + "four_spheroids_" + std::to_string(rank_of_this()) + ".yaml";
  {
    std::ofstream f(path);
    f << "time: {end: 1.0, output_interval: 0.5}\nintegrator: {method: ida, relative_tolerance: 1.0e-6, absolute_tolerance: 1.0e-8}\ngrowth: {cycle_time: 2.0, division_plane: random, seed: 3, max_cells: 8}\ncells:\n";
    for (int c = 0; c < 4; ++c)
      f << "  - {center: [" << 7 * c << ", 0, 0], semi_axes: [2.6, 0.62, " << 0.62 + 0.1 * c
        << "], level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.1}\n";
  }
  return read_scenario(path);
}

// Four unit spheres in a row (level 1), neighbours overlapping (centres 1.9 apart).
Scenario row_of_four_overlapping() {
  const std::string path = ::testing::TempDir() + "row_of_four_" + std::to_string(rank_of_this()) + ".yaml";
  {
    std::ofstream f(path);
    f << "time: {end: 1.0, output_interval: 0.5}\nintegrator: {method: ida}\ncells:\n";
    for (int c = 0; c < 4; ++c)
      f << "  - {center: [" << 1.9 * c << ", 0, 0], radius: 1.0, level: 1, tension: 1.0, viscosity: 1.0, friction: 0.1}\n";
  }
  return read_scenario(path);
}

// The owners' work, noting the cells this rank computed.
class CountingOwners : public CellWork {
 public:
  explicit CountingOwners(std::map<CellId, int> owners) : owners_(MPI_COMM_WORLD, std::move(owners)) {}
  bool computes(CellId id) const override {
    const bool mine = owners_.computes(id);
    if (mine) computed.insert(id);
    return mine;
  }
  std::string share(std::map<CellId, std::vector<double>>& r, const std::string& failure) const override {
    return owners_.share(r, failure);
  }
  mutable std::set<CellId> computed;

 private:
  OwnersCompute owners_;
};

// Cell c (by index) owned by rank c mod ranks; returns how many this rank owns.
std::shared_ptr<CountingOwners> owned_round_robin(const CellPopulation& cells, int& mine) {
  std::map<CellId, int> owners;
  mine = 0;
  for (int c = 0; c < cells.system->num_cells(); ++c) {
    owners[cells.system->cell_id(c)] = c % ranks();
    mine += c % ranks() == rank_of_this();
  }
  return std::make_shared<CountingOwners>(owners);
}

void expect_same_population(const CellPopulation& serial, const CellPopulation& distributed) {
  ASSERT_EQ(serial.system->num_cells(), distributed.system->num_cells());
  EXPECT_EQ(serial.y, distributed.y);
  for (int c = 0; c < serial.system->num_cells(); ++c) {
    const CellId id = serial.system->cell_id(c);
    ASSERT_EQ(id, distributed.system->cell_id(c));
    EXPECT_EQ(serial.system->cell(c).mesh->triangles(), distributed.system->cell(c).mesh->triangles());
    EXPECT_TRUE(serial.material.at(id) == distributed.material.at(id)) << "cell " << id;
    EXPECT_EQ(serial.system->cell(c).pressure.V0(0), distributed.system->cell(c).pressure.V0(0));
  }
}

}  // namespace

TEST(DistributedEvents, EachCellsOwnerComputesHerWorkAndEveryRankGetsTheSerialPopulation) {
  const Scenario s = four_spheroids();
  CellPopulation serial = founding_population(s), distributed = founding_population(s);
  int mine = 0;

  // Remeshing (every cell is past the threshold).
  auto work = owned_round_robin(distributed, mine);
  distributed.work = work;
  const auto m1 = RemeshingEvent(2.5, true).apply(1.0, serial);
  const auto m2 = RemeshingEvent(2.5, true).apply(1.0, distributed);
  ASSERT_TRUE(m1 && m2);
  EXPECT_EQ(m1->description, m2->description);
  EXPECT_EQ(int(work->computed.size()), mine);
  expect_same_population(serial, distributed);

  // Reparametrisation (by its period, so every cell is due) of the remeshed nets.
  const std::vector<double> start = serial.y;
  work = owned_round_robin(distributed, mine);
  distributed.work = work;
  ReparametrisationOptions options;
  options.max_iterations = 3;  // a few pseudo-steps move the points (each is ~0.1 s per cell)
  const auto r1 = ReparametrisationEvent(0, 0.5, options).apply(0.5, serial);
  const auto r2 = ReparametrisationEvent(0, 0.5, options).apply(0.5, distributed);
  ASSERT_TRUE(r1 && r2);
  EXPECT_EQ(r1->description, r2->description);
  EXPECT_NE(serial.y, start);  // the points moved: the shared numbers were used
  EXPECT_EQ(int(work->computed.size()), mine);
  expect_same_population(serial, distributed);

  // Division: every founder divides at t = 2; the daughters are born on every rank alike.
  work = owned_round_robin(distributed, mine);
  distributed.work = work;
  DivisionEvent d1(s.growth), d2(s.growth);
  const double t = d1.next_stop(serial);
  const auto v1 = d1.apply(t, serial);
  const auto v2 = d2.apply(t, distributed);
  ASSERT_TRUE(v1 && v2);
  EXPECT_EQ(v1->description, v2->description);
  // The mothers by their owners; the daughters' intersection check by rank id mod ranks.
  int daughters_here = 0;
  for (int c = 0; c < distributed.system->num_cells(); ++c)
    daughters_here += distributed.system->cell_id(c) % ranks() == rank_of_this();
  EXPECT_EQ(int(work->computed.size()), mine + daughters_here);
  EXPECT_EQ(distributed.system->num_cells(), 8);
  expect_same_population(serial, distributed);
  for (const auto& [id, lineage] : serial.lineage) EXPECT_EQ(lineage.birth_volume, distributed.lineage.at(id).birth_volume);
}

TEST(DistributedEvents, AFailureOnOneRankStopsEveryRankWithItsMessage) {
  std::map<CellId, int> owners = {{0, 0}, {1, ranks() - 1}};
  const OwnersCompute work(MPI_COMM_WORLD, owners);
  try {
    compute_each(work, {0, 1}, [](CellId id) -> std::vector<double> {
      if (id == 1) throw std::runtime_error("cell 1 is not star-shaped");
      return {1.0};
    });
    ADD_FAILURE() << "no rank threw";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "cell 1 is not star-shaped");
  }
  // Without a failure every rank gets every cell's numbers, from whichever rank computed them.
  const auto all = compute_each(work, {0, 1, 2}, [](CellId id) { return std::vector<double>{double(id), 2.0 * id}; });
  ASSERT_EQ(all.size(), 3u);
  for (const auto& [id, numbers] : all) EXPECT_EQ(numbers, (std::vector<double>{double(id), 2.0 * id}));
}

// The guard distributed: each rank tessellates her cells and those whose boxes come near
// them, and the union over the ranks is the serial search's set — crossings between cells on
// two ranks and a cell through herself included — while no rank tessellates every cell.
TEST(DistributedEvents, TheOwnersFindEveryCrossingTheSerialSearchFinds) {
  const Scenario s = row_of_four_overlapping();
  CellPopulation serial = founding_population(s), distributed = founding_population(s);
  // Cell 3 folded through herself: her rightmost control point pulled through to the far side.
  for (CellPopulation* p : {&serial, &distributed}) {
    const int off = p->system->first_dof(3);
    int right = 0;
    for (int a = 0; a < p->system->cell(3).num_vertices(); ++a)
      if (p->y[off + 3 * a] > p->y[off + 3 * right]) right = a;
    p->y[off + 3 * right] -= 5.5;
  }
  const std::size_t every = std::size_t(1) << 30;  // no cap: the sets compare exactly
  const std::set<ElementCrossing> all = serial.crossings(serial.y, nullptr, every);
  bool self = false;
  for (const auto& p : all) self = self || (p[0] == 3 && p[2] == 3);
  ASSERT_TRUE(self) << "cell 3 is not folded through herself: nothing tested";

  // Contiguous owners (cells 0-1 | 2-3 on 2 ranks), so that a rank's neighbours are not all cells.
  std::map<CellId, int> owners;
  for (int c = 0; c < 4; ++c) owners[distributed.system->cell_id(c)] = c * ranks() / 4;
  distributed.work = std::make_shared<OwnersCompute>(MPI_COMM_WORLD, owners);
  std::vector<Tessellation> surfaces;
  EXPECT_EQ(distributed.crossings(distributed.y, &surfaces, every), all);
  if (ranks() > 1) {
    bool across = false;
    for (const auto& p : all) across = across || owners.at(distributed.system->cell_id(p[0])) != owners.at(distributed.system->cell_id(p[2]));
    EXPECT_TRUE(across) << "no crossing between cells of two ranks: nothing tested";
    int tessellated = 0;
    for (const Tessellation& t : surfaces) tessellated += !t.triangles.empty();
    MPI_Allreduce(MPI_IN_PLACE, &tessellated, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
    EXPECT_LT(tessellated, ranks() * 4) << "every rank tessellated every cell";
  }
}
