#include <gtest/gtest.h>

#include <fstream>

#include "io/trajectory_file.hpp"
#include "support/reference_trajectory.hpp"

using namespace activesurf;

namespace ref = reference_trajectory;

TEST(TrajectoryFile, EveryColumnRoundTripsExactly) {
  const std::string path = ::testing::TempDir() + "traj_roundtrip.h5";
  ref::write(path);
  EXPECT_EQ(trajectory_frame_count(path), ref::kFrames);
  for (int k : {0, 1, 2, 3, 4, -1}) {
    const int frame = k < 0 ? ref::kFrames + k : k;
    const TrajectoryFrame r = read_trajectory_frame(path, k);
    const TrajectoryFrame e = ref::frame(frame);
    EXPECT_EQ(r.time, e.time);
    EXPECT_EQ(r.statistics, ref::statistics(frame));
    ASSERT_EQ(r.cells.size(), e.cells.size());
    for (std::size_t c = 0; c < e.cells.size(); ++c) {
      const CellLineage expected = ref::lineage(static_cast<int>(e.cells[c].id));
      EXPECT_EQ(r.cells[c].id, e.cells[c].id);
      EXPECT_EQ(r.cells[c].lineage.parent, expected.parent);
      EXPECT_EQ(r.cells[c].lineage.birth_time, expected.birth_time);
      EXPECT_EQ(r.cells[c].lineage.generation, expected.generation);
      EXPECT_EQ(r.cells[c].lineage.founder, expected.founder);
      EXPECT_EQ(r.cells[c].lineage.birth_volume, expected.birth_volume);
      EXPECT_EQ(r.cells[c].triangles, ref::triangles(frame, static_cast<int>(e.cells[c].id)));
      EXPECT_EQ(r.cells[c].positions, e.cells[c].positions);
      EXPECT_EQ(r.cells[c].velocities, e.cells[c].velocities);
      EXPECT_EQ(r.cells[c].pressure, e.cells[c].pressure);
      EXPECT_EQ(r.cells[c].volume, e.cells[c].volume);
      EXPECT_EQ(r.cells[c].area, e.cells[c].area);
      EXPECT_EQ(r.cells[c].energy, e.cells[c].energy);
      EXPECT_EQ(r.cells[c].adhesion_energy, e.cells[c].adhesion_energy);
      EXPECT_EQ(r.cells[c].contact_area, e.cells[c].contact_area);
      EXPECT_EQ(r.cells[c].remeshed_aspect, e.cells[c].remeshed_aspect);
      EXPECT_EQ(r.cells[c].surface_positions, e.cells[c].surface_positions);
      EXPECT_EQ(r.cells[c].surface_velocities, e.cells[c].surface_velocities);
    }
  }
}

TEST(TrajectoryFile, UnreadableOrForeignFilesAndMissingFramesGiveClearErrors) {
  auto message = [](const std::string& path, int frame) {
    try {
      read_trajectory_frame(path, frame);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("/nonexistent/run.h5", 0).find("/nonexistent/run.h5: cannot open as an HDF5 file"), std::string::npos);
  const std::string text = ::testing::TempDir() + "not_hdf5.h5";
  std::ofstream(text) << "hello";
  EXPECT_NE(message(text, 0).find("cannot open as an HDF5 file"), std::string::npos);
  const std::string path = ::testing::TempDir() + "traj_short.h5";
  {
    TrajectoryWriter w(path, {ref::topology(0, 0), ref::topology(0, 1)}, {});
    w.append(ref::frame(0), {});
  }
  EXPECT_NE(message(path, 5).find("has 1 frames (0 to 0, or -1 to -1 from the end); frame 5 does not exist"),
            std::string::npos);
  EXPECT_NE(message(path, -3).find("frame -3 does not exist"), std::string::npos);  // as given, not -2
}

// Cells that come and go: the file stays readable while cells are added (the writer closes
// and reopens it), and the writer refuses frames that would break the one-row-per-living-
// frame rule instead of writing a file the readers would misread.
TEST(TrajectoryFile, ChangingCellsStayReadableAndConsistent) {
  const std::string path = ::testing::TempDir() + "traj_cells_change.h5";
  auto message = [](auto&& write) {
    try {
      write();
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  TrajectoryWriter w(path, {ref::topology(0, 0), ref::topology(0, 1)}, {});
  w.append(ref::frame(0), ref::statistics(0));
  w.append(ref::frame(1), ref::statistics(1));
  w.prepare({ref::topology(2, 0), ref::topology(2, 2), ref::topology(2, 3)});
  EXPECT_EQ(read_trajectory_frame(path, 1).cells.at(1).positions, ref::frame(1).cells.at(1).positions);
  TrajectoryWriter::CellTopology anonymous = ref::topology(2, 2);
  anonymous.id = -1;
  EXPECT_NE(message([&] { w.prepare({anonymous}); }).find("a cell needs an id"), std::string::npos);
  TrajectoryFrame unknown = ref::frame(2);
  unknown.cells[1].id = 7;
  EXPECT_NE(message([&] { w.append(unknown, {}); }).find("frame has cell 7, which is not in the file"), std::string::npos);
  w.append(ref::frame(2), ref::statistics(2));
  TrajectoryFrame back = ref::frame(2);
  back.cells[1].id = 1;  // the mother, ended at frame 1
  EXPECT_NE(message([&] { w.append(back, {}); }).find("cell 1 missed a frame"), std::string::npos);
  EXPECT_EQ(w.frames(), 3);
  const TrajectoryFrame last = read_trajectory_frame(path, -1);
  ASSERT_EQ(last.cells.size(), 3u);
  EXPECT_EQ(last.cells[2].id, 3);
  EXPECT_EQ(last.cells[2].positions, ref::frame(2).cells[2].positions);
  // A remeshed cell must be written on its new mesh: a frame of the old vertex count is refused.
  w.prepare({ref::topology(3, 0), ref::topology(3, 2), ref::topology(3, 3)});
  EXPECT_NE(message([&] { w.append(ref::frame(2), {}); }).find("frame has the wrong vertex count"), std::string::npos);
  w.append(ref::frame(3), ref::statistics(3));
  EXPECT_EQ(read_trajectory_frame(path, -1).cells.at(0).triangles, ref::triangles(3, 0));
  EXPECT_EQ(read_trajectory_frame(path, -2).cells.at(0).triangles, ref::triangles(2, 0));
  ASSERT_EQ(w.cells().size(), 5u);  // cells 0, 1, 2, 3 and cell 0's second mesh
  EXPECT_EQ(w.cells().back().group, "/cells/0/mesh_1");
  EXPECT_EQ(w.cells().back().first_frame, 3);
}
