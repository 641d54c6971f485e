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
  for (int k : {0, 1, 2, -1}) {
    const int frame = k < 0 ? ref::kFrames + k : k;
    const TrajectoryFrame r = read_trajectory_frame(path, k);
    const TrajectoryFrame e = ref::frame(frame);
    EXPECT_EQ(r.time, e.time);
    EXPECT_EQ(r.statistics, ref::statistics(frame));
    ASSERT_EQ(r.cells.size(), std::size_t(ref::kCells));
    for (int c = 0; c < ref::kCells; ++c) {
      EXPECT_EQ(r.cells[c].positions, e.cells[c].positions);
      EXPECT_EQ(r.cells[c].velocities, e.cells[c].velocities);
      EXPECT_EQ(r.cells[c].pressure, e.cells[c].pressure);
      EXPECT_EQ(r.cells[c].volume, e.cells[c].volume);
      EXPECT_EQ(r.cells[c].area, e.cells[c].area);
      EXPECT_EQ(r.cells[c].energy, e.cells[c].energy);
      EXPECT_EQ(r.cells[c].adhesion_energy, e.cells[c].adhesion_energy);
      EXPECT_EQ(r.cells[c].contact_area, e.cells[c].contact_area);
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
    TrajectoryWriter w(path, std::vector<TrajectoryWriter::CellTopology>(
                                 2, {ref::kVertices, {0, 1, 2}, ref::kSurfacePoints, ref::kSurfaceTriangles}),
                       {});
    w.append(ref::frame(0), {});
  }
  EXPECT_NE(message(path, 5).find("has 1 frames (0 to 0, or -1 to -1 from the end); frame 5 does not exist"),
            std::string::npos);
  EXPECT_NE(message(path, -3).find("frame -3 does not exist"), std::string::npos);  // as given, not -2
}
