#include <gtest/gtest.h>

#include <fstream>

#include "io/trajectory_file.hpp"

using namespace activesurf;

namespace {
TrajectoryFrame frame(double t, int n) {
  TrajectoryFrame f;
  f.time = t;
  for (int c = 0; c < 2; ++c) {
    CellFrame cf;
    for (int i = 0; i < 3 * n; ++i) {
      cf.positions.push_back(t + c + 0.001 * i);
      cf.velocities.push_back(-t - 0.01 * i);
    }
    cf.pressure = 2 + t, cf.volume = 4 + c, cf.area = 12 + t, cf.energy = 13 - t;
    f.cells.push_back(cf);
  }
  return f;
}
}  // namespace

TEST(TrajectoryFile, FramesRoundTripExactly) {
  const std::string path = ::testing::TempDir() + "traj_roundtrip.h5";
  {
    TrajectoryWriter w(path, {{4, {0, 1, 2, 0, 2, 3}}, {4, {0, 1, 2, 0, 2, 3}}}, {{"code", "test"}});
    for (int k = 0; k < 3; ++k) w.append(frame(0.5 * k, 4), {double(k), 1, 2, 3});
  }
  EXPECT_EQ(trajectory_frame_count(path), 3);
  for (int k : {0, 1, 2, -1}) {
    const TrajectoryFrame r = read_trajectory_frame(path, k);
    const TrajectoryFrame e = frame(0.5 * (k < 0 ? 2 : k), 4);
    EXPECT_EQ(r.time, e.time);
    ASSERT_EQ(r.cells.size(), 2u);
    for (int c = 0; c < 2; ++c) {
      EXPECT_EQ(r.cells[c].positions, e.cells[c].positions);
      EXPECT_EQ(r.cells[c].velocities, e.cells[c].velocities);
      EXPECT_EQ(r.cells[c].pressure, e.cells[c].pressure);
      EXPECT_EQ(r.cells[c].energy, e.cells[c].energy);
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
    TrajectoryWriter w(path, {{4, {0, 1, 2}}, {4, {0, 1, 2}}}, {});
    w.append(frame(0, 4), {});
  }
  EXPECT_NE(message(path, 5).find("has 1 frames; frame 5 does not exist"), std::string::npos);
}
