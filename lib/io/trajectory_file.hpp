#pragma once
#include <hdf5.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace activesurf {

// Per-cell data of one output frame.
struct CellFrame {
  std::vector<double> positions;   // 3 N_v, vertex-major (x, y, z of vertex 0, then 1, ...)
  std::vector<double> velocities;  // 3 N_v
  double pressure = 0, volume = 0, area = 0, energy = 0;
  double adhesion_energy = 0, contact_area = 0;  // the cell's share; energy-equivalent patch area
  // The limit surface as simulated (LimitTessellator: the limit points of the control vertices,
  // then of the edge midpoints), for viewing; 3 M each, vertex-major.
  std::vector<double> surface_positions, surface_velocities;
};

struct TrajectoryFrame {
  double time = 0;
  std::vector<CellFrame> cells;
  // The /statistics row as read back (steps, residual evaluations, Jacobian evaluations,
  // linear setups, nonlinear iterations, nonlinear failures, error-test failures, last step);
  // the writer takes it as a separate argument.
  std::vector<double> statistics;
};

// A frame could not be written (full disk, file-size limit, I/O error). The file keeps every
// earlier frame, readable; the writer refuses further frames and does not flush again.
struct TrajectoryWriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// HDF5 trajectory written in SWMR mode (single writer, multiple readers): every dataset is
// created up front and frames are appended to extendible datasets, each append flushed, so
// a run killed at any moment leaves a file that opens with every completed frame (HDF5's
// SWMR guarantee). Layout in docs/output-format.md.
class TrajectoryWriter {
 public:
  struct CellTopology {
    int num_vertices;
    std::vector<int> triangles;  // 3 per control triangle
    int num_surface_points;      // of the limit-surface tessellation
    std::vector<int> surface_triangles;  // 3 per tessellation triangle
  };
  TrajectoryWriter(const std::string& path, const std::vector<CellTopology>& cells,
                   const std::vector<std::pair<std::string, std::string>>& metadata);
  ~TrajectoryWriter();
  TrajectoryWriter(const TrajectoryWriter&) = delete;
  TrajectoryWriter& operator=(const TrajectoryWriter&) = delete;

  void append(const TrajectoryFrame& frame, const std::vector<double>& statistics);
  int frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  hid_t file_ = -1;
  std::string path_;
  struct CellDatasets {
    hid_t positions, velocities, scalars, surface_positions, surface_velocities;
  };
  int frames_ = 0;
  bool failed_ = false;  // a frame was started and not completed
  std::vector<CellTopology> topology_;
  hid_t time_ = -1, statistics_ = -1;
  std::vector<CellDatasets> cells_;
};

// Reads frame `frame` (negative counts from the end: -1 is the last); throws
// std::runtime_error naming the file when it is missing, unreadable or not a trajectory.
TrajectoryFrame read_trajectory_frame(const std::string& path, int frame);
int trajectory_frame_count(const std::string& path);

}  // namespace activesurf
