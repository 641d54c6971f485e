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
  const std::vector<TrajectoryWriter::CellTopology> cells(2, {4, {0, 1, 2, 0, 2, 3}, 9, std::vector<int>(24, 0)});
  write_xdmf(path, "run.h5", {0.0, 0.5}, cells);
  const std::string good = contents(path);
  ASSERT_NE(good.find("frame 1"), std::string::npos);

  std::vector<double> many(400);
  for (std::size_t k = 0; k < many.size(); ++k) many[k] = 0.5 * k;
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
