#pragma once
#include <hdf5.h>

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace activesurf {

// Where a cell comes from (cell division, paper Sec. 3.4): its parent's id (-1 for a cell of
// the scenario), the time of its birth, its generation (0 for the scenario's cells), the
// scenario cell its lineage started from (its parameters), and its target volume at birth
// (V0(t) = birth_volume (1 + (t - birth_time) / t_D) while it grows).
struct CellLineage {
  std::int64_t parent = -1;
  double birth_time = 0;
  int generation = 0;
  int founder = 0;
  double birth_volume = 0;
};

// Per-cell data of one output frame.
struct CellFrame {
  std::int64_t id = -1;  // the cell's id; -1: the cell's position in the frame
  std::vector<double> positions;   // 3 N_v, vertex-major (x, y, z of vertex 0, then 1, ...)
  std::vector<double> velocities;  // 3 N_v
  double pressure = 0, volume = 0, area = 0, energy = 0;
  double adhesion_energy = 0, contact_area = 0;  // the cell's share; energy-equivalent patch area
  // The remeshing event's memory: the worst aspect ratio of the cell's net right after its last
  // remesh (0: never remeshed), which decides when it is remeshed again; a restart needs it.
  double remeshed_aspect = 0;
  // The limit surface as simulated (LimitTessellator: the limit points of the control vertices,
  // then of the edge midpoints), for viewing; 3 M each, vertex-major.
  std::vector<double> surface_positions, surface_velocities;
  // Filled by the reader: the lineage and the control triangles (3 per triangle).
  CellLineage lineage;
  std::vector<int> triangles;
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

// The layout of a trajectory file in one line, written to its `layout` attribute (the
// table in docs/output-format.md spells it out).
extern const char* const kTrajectoryLayout;

// HDF5 trajectory written in SWMR mode (single writer, multiple readers): frames are
// appended to extendible datasets, each append flushed, so a run killed at any moment leaves
// a file that opens with every completed frame (HDF5's SWMR guarantee). The set of cells may
// change between frames (division): each cell has its group /cells/<id>, created when the
// cell first appears, holding the rows of the frames it lives in, from its `first_frame` on.
// A cell's control mesh may change too (remeshing) while its id stays: the rows on its first
// mesh are in /cells/<id>, those on its k-th new mesh in /cells/<id>/mesh_<k> (triangles and
// the per-frame datasets, with its own `first_frame`).
// SWMR cannot create groups, so adding cells or meshes closes the file (complete on disk),
// reopens it, creates the groups and starts SWMR writing again. Layout in docs/output-format.md.
class TrajectoryWriter {
 public:
  struct CellTopology {
    int num_vertices;
    std::vector<int> triangles;  // 3 per control triangle
    int num_surface_points;      // of the limit-surface tessellation
    std::vector<int> surface_triangles;  // 3 per tessellation triangle
    std::int64_t id = -1;        // -1: the cell's position in the constructor's list
    CellLineage lineage;
  };
  // The frames of one cell on one control mesh, as written so far: its topology, the frames
  // first_frame + k (k < rows), and the group holding its datasets.
  struct WrittenCell {
    CellTopology topology;
    int first_frame = 0, rows = 0;
    int mesh = 0;       // 0: the cell's first mesh, k: its k-th remesh
    std::string group;  // "/cells/<id>" or "/cells/<id>/mesh_<k>"
  };
  TrajectoryWriter(const std::string& path, const std::vector<CellTopology>& cells,
                   const std::vector<std::pair<std::string, std::string>>& metadata);
  ~TrajectoryWriter();
  TrajectoryWriter(const TrajectoryWriter&) = delete;
  TrajectoryWriter& operator=(const TrajectoryWriter&) = delete;

  // Makes the file ready for a frame of the cells `living` (ids >= 0): a cell not in the file
  // gets its group, one whose control triangles differ from its current mesh's gets a new
  // mesh group; both take effect from the next frame. Nothing is reopened when nothing changed.
  void prepare(const std::vector<CellTopology>& living);
  // Appends a frame of the living cells (each known; a cell that misses a frame has ended
  // and cannot come back).
  void append(const TrajectoryFrame& frame, const std::vector<double>& statistics);
  int frames() const { return frames_; }
  const std::string& path() const { return path_; }
  // Every stretch of every cell of the file, living or ended, in the order they were added.
  const std::vector<WrittenCell>& cells() const { return written_; }

 private:
  void open_for_swmr(bool create, const std::vector<std::pair<std::string, std::string>>& metadata);
  void create_cell(const CellTopology& cell);
  // The datasets of a cell's stretch on a new mesh, in `group` (existing).
  void create_mesh(const CellTopology& cell, int mesh, const std::string& group);
  void close_datasets();
  hid_t file_ = -1;
  std::string path_;
  struct CellDatasets {
    std::size_t written;  // its current stretch in written_
    hid_t positions, velocities, scalars, surface_positions, surface_velocities;
  };
  int frames_ = 0;
  bool failed_ = false;  // a frame was started and not completed
  hid_t time_ = -1, statistics_ = -1;
  std::map<std::int64_t, CellDatasets> cells_;
  std::vector<WrittenCell> written_;
};

// Reads frame `frame` (negative counts from the end: -1 is the last): the cells living in it,
// by increasing id, with their lineage and triangles; throws std::runtime_error naming the
// file when it is missing, unreadable or not a trajectory.
TrajectoryFrame read_trajectory_frame(const std::string& path, int frame);
int trajectory_frame_count(const std::string& path);

}  // namespace activesurf
