#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "simulation/xdmf_writer.hpp"

using namespace activesurf;

namespace {
std::string contents(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(XdmfSidecar, PathBesideTheTrajectory) {
  EXPECT_EQ(xdmf_sidecar_path("out/run.h5"), "out/run.xdmf");
  EXPECT_EQ(xdmf_sidecar_path("run.hdf5"), "run.hdf5.xdmf");
}

// A write that fails (here: the file-size limit, as on a full disk) must report why and leave
// the previous, complete sidecar in place rather than renaming a short file over it.
TEST(XdmfSidecar, FailedWriteKeepsThePreviousSidecar) {
  const std::string path = ::testing::TempDir() + "sidecar_limit.xdmf";
  std::vector<TrajectoryWriter::WrittenCell> cells(
      2, {{4, {0, 1, 2, 0, 2, 3}, 9, std::vector<int>(24, 0), 0, {}}, 0, 2, 0, "/cells/0"});
  cells[1].topology.id = 1;
  cells[1].group = "/cells/1";
  write_xdmf(path, "run.h5", {0.0, 0.5}, cells);
  const std::string good = contents(path);
  ASSERT_NE(good.find("frame 1"), std::string::npos);

  std::vector<double> many(400);
  for (std::size_t k = 0; k < many.size(); ++k) many[k] = 0.5 * k;
  for (auto& cell : cells) cell.rows = static_cast<int>(many.size());
  rlimit saved{};
  getrlimit(RLIMIT_FSIZE, &saved);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 4 * good.size();
  setrlimit(RLIMIT_FSIZE, &small);
  std::string error;
  try {
    write_xdmf(path, "run.h5", many, cells);
  } catch (const TrajectoryWriteError& e) {
    error = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);

  EXPECT_NE(error.find(path + ": cannot write the XDMF sidecar (File too large)"), std::string::npos) << error;
  EXPECT_EQ(contents(path), good);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

// Cells that come and go: each frame lists the cells living in it, each read from its own row
// (frame - first_frame) of a dataset holding its own number of rows; a remeshed cell from
// the group of its mesh at that frame.
TEST(XdmfSidecar, EachFrameShowsTheCellsLivingInIt) {
  const std::string path = ::testing::TempDir() + "sidecar_division.xdmf";
  auto cell = [](std::int64_t id, int first, int rows, int points = 9, std::string group = "") {
    return TrajectoryWriter::WrittenCell{{4, {0, 1, 2, 0, 2, 3}, points, std::vector<int>(24, 0), id, {}},
                                         first, rows, group.empty() ? 0 : 1,
                                         group.empty() ? "/cells/" + std::to_string(id) : group};
  };
  write_xdmf(path, "run.h5", {0.0, 0.5, 1.0, 1.5, 2.0},
             {cell(0, 0, 4), cell(1, 0, 2), cell(2, 2, 3), cell(3, 2, 3), cell(0, 4, 1, 11, "/cells/0/mesh_1")});
  const std::string text = contents(path);
  std::vector<std::string> frames;
  for (std::size_t at = text.find("<Grid Name=\"frame "); at != std::string::npos;) {
    const std::size_t next = text.find("<Grid Name=\"frame ", at + 1);
    frames.push_back(text.substr(at, next == std::string::npos ? std::string::npos : next - at));
    at = next;
  }
  ASSERT_EQ(frames.size(), 5u);
  auto shows = [](const std::string& frame, int id) {
    return frame.find("<Grid Name=\"cell " + std::to_string(id) + "\"") != std::string::npos;
  };
  for (int f = 0; f < 5; ++f) {
    EXPECT_TRUE(shows(frames[f], 0));
    EXPECT_EQ(shows(frames[f], 1), f < 2) << "frame " << f;
    EXPECT_EQ(shows(frames[f], 2), f >= 2) << "frame " << f;
    EXPECT_EQ(shows(frames[f], 3), f >= 2) << "frame " << f;
  }
  // Frame 3 is row 1 of cell 3's three rows of 9 limit points, and row 3 of cell 0's four.
  EXPECT_NE(frames[3].find("1 0 0 1 1 1 1 9 3</DataItem><DataItem Dimensions=\"3 9 3\" NumberType=\"Float\" "
                           "Precision=\"8\" Format=\"HDF\">run.h5:/cells/3/surface_positions"),
            std::string::npos);
  EXPECT_NE(frames[3].find("3 0 0 1 1 1 1 9 3</DataItem><DataItem Dimensions=\"4 9 3\" NumberType=\"Float\" "
                           "Precision=\"8\" Format=\"HDF\">run.h5:/cells/0/surface_positions"),
            std::string::npos);
  // Frame 4: cell 0 once, on its new mesh (row 0 of the one row of 11 points in mesh_1).
  EXPECT_EQ(frames[4].find("<Grid Name=\"cell 0\""), frames[4].rfind("<Grid Name=\"cell 0\""));
  EXPECT_NE(frames[4].find("0 0 0 1 1 1 1 11 3</DataItem><DataItem Dimensions=\"1 11 3\" NumberType=\"Float\" "
                           "Precision=\"8\" Format=\"HDF\">run.h5:/cells/0/mesh_1/surface_positions"),
            std::string::npos);
  EXPECT_NE(frames[4].find("run.h5:/cells/0/mesh_1/surface_triangles"), std::string::npos);
}
