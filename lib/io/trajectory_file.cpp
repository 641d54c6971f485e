#include "io/trajectory_file.hpp"

#include "io/hdf5_file.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace activesurf {
namespace {

// HDF5 closes every open file at process exit, flushing its metadata cache. After a failed
// write (full disk, file-size limit) that flush is what breaks the file: it records an end
// of file beyond the data on disk (unreadable: "truncated file") and can crash in the
// library's termination. So HDF5's own exit handler is replaced by one that shuts the
// library down only if no trajectory write failed; after a failure the writer's file is
// never flushed again and keeps what the last successful flush wrote (every complete frame).
std::atomic<bool> a_write_failed{false};
const bool kHdf5ExitHandler = [] {
  H5dont_atexit();  // before HDF5 initialises: this runs during static initialisation
  std::atexit([] {
    if (!a_write_failed) H5close();
  });
  return true;
}();

constexpr int kStatistics = 8;
// Scalars per cell and frame (the 7th, the remeshing event's memory, since the second
// hardening round; files before it have 6).
constexpr int kScalars = 7;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what);
}

hid_t extendible(hid_t file, const std::string& path, const std::string& name, std::vector<hsize_t> frame_dims,
                 hid_t type) {
  std::vector<hsize_t> dims{0}, max{H5S_UNLIMITED}, chunk{1};
  for (auto d : frame_dims) dims.push_back(d), max.push_back(d), chunk.push_back(d);
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max.data());
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
  const hid_t set = H5Dcreate2(file, name.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  H5Pclose(dcpl);
  H5Sclose(space);
  if (set < 0) fail(path, "cannot create dataset " + name);
  return set;
}

// Writes row `row` of `set` (the data of frame `frame`, named in errors).
void append_row(const std::string& path, hid_t set, int row, int frame, const void* data, hid_t type) {
  const hid_t space0 = H5Dget_space(set);
  const int rank = H5Sget_simple_extent_ndims(space0);
  std::vector<hsize_t> dims(rank);
  H5Sget_simple_extent_dims(space0, dims.data(), nullptr);
  H5Sclose(space0);
  dims[0] = static_cast<hsize_t>(row) + 1;
  if (H5Dset_extent(set, dims.data()) < 0) {
    a_write_failed = true;
    throw TrajectoryWriteError(path + ": cannot extend the datasets for frame " + std::to_string(frame));
  }
  const hid_t space = H5Dget_space(set);
  std::vector<hsize_t> start(rank, 0), count = dims;
  start[0] = static_cast<hsize_t>(row);
  count[0] = 1;
  H5Sselect_hyperslab(space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  const hid_t mem = H5Screate_simple(rank, count.data(), nullptr);
  const herr_t status = H5Dwrite(set, type, mem, space, H5P_DEFAULT, data);
  H5Sclose(mem);
  H5Sclose(space);
  if (status < 0 || H5Dflush(set) < 0) {
    const int error = errno;
    a_write_failed = true;
    throw TrajectoryWriteError(path + ": cannot write frame " + std::to_string(frame) +
                               (error != 0 ? std::string(" (") + std::strerror(error) + ")" : std::string()));
  }
}

}  // namespace

namespace {

const char* const kCellDatasets[] = {"positions", "velocities", "scalars", "surface_positions", "surface_velocities"};

}  // namespace

const char* const kTrajectoryLayout =
    "time (F); statistics (F x 8); cells/<c>/{triangles (T x 3), positions (F_c x N x 3), velocities (F_c x N x 3), "
    "scalars (F_c x 7: pressure, volume, area, energy, adhesion energy share, contact area, remeshed aspect ratio), "
    "surface_triangles "
    "(4T x 3), surface_positions (F_c x M x 3), surface_velocities (F_c x M x 3)}, <c> the cell id, its F_c rows the "
    "frames first_frame, first_frame + 1, ... (attributes first_frame, parent, birth_time, generation, founder, "
    "birth_volume); after the k-th remesh of a cell the same datasets (and first_frame) in cells/<c>/mesh_<k>";

TrajectoryWriter::TrajectoryWriter(const std::string& path, const std::vector<CellTopology>& cells,
                                   const std::vector<std::pair<std::string, std::string>>& metadata)
    : path_(path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  open_for_swmr(true, metadata);
  std::vector<CellTopology> numbered = cells;
  for (std::size_t c = 0; c < numbered.size(); ++c)
    if (numbered[c].id < 0) numbered[c].id = static_cast<std::int64_t>(c);
  for (const CellTopology& cell : numbered) create_cell(cell);
  if (H5Fstart_swmr_write(file_) < 0) fail(path, "cannot start SWMR writing");
}

void TrajectoryWriter::open_for_swmr(bool create, const std::vector<std::pair<std::string, std::string>>& metadata) {
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_libver_bounds(fapl, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);  // required by SWMR
  // No file lock for the writer: a reader watching the run (h5py, activesurf-plot) holds a
  // shared lock, which would make the reopen after a birth or a remesh fail and end the run
  // (measured: a reader polling every 20 ms stopped a growing run at its second division).
  // SWMR readers are made for a writer they do not block; it is the reader that must reopen.
  H5Pset_file_locking(fapl, false, true);
  file_ = create ? H5Fcreate(path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl) : H5Fopen(path_.c_str(), H5F_ACC_RDWR, fapl);
  H5Pclose(fapl);
  if (file_ < 0) fail(path_, create ? "cannot create HDF5 file" : "cannot reopen to add cells");
  if (!create) {
    time_ = H5Dopen2(file_, "/time", H5P_DEFAULT);
    statistics_ = H5Dopen2(file_, "/statistics", H5P_DEFAULT);
    for (auto& [id, d] : cells_) {
      const std::string g = written_[d.written].group + "/";
      hid_t* sets[] = {&d.positions, &d.velocities, &d.scalars, &d.surface_positions, &d.surface_velocities};
      for (int k = 0; k < 5; ++k) *sets[k] = H5Dopen2(file_, (g + kCellDatasets[k]).c_str(), H5P_DEFAULT);
    }
    return;
  }
  for (const auto& [name, value] : metadata) hdf5::attribute(file_, path_, "/", name, value);
  hdf5::attribute(file_, path_, "/", "layout", std::string(kTrajectoryLayout));
  H5Gclose(H5Gcreate2(file_, "/cells", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  time_ = extendible(file_, path_, "/time", {}, H5T_NATIVE_DOUBLE);
  statistics_ = extendible(file_, path_, "/statistics", {kStatistics}, H5T_NATIVE_DOUBLE);
}

void TrajectoryWriter::create_cell(const CellTopology& cell) {
  if (cells_.count(cell.id)) fail(path_, "cell " + std::to_string(cell.id) + " is already in the file");
  const std::string g = "/cells/" + std::to_string(cell.id);
  const hid_t group = H5Gcreate2(file_, g.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (group < 0) fail(path_, "cannot create group " + g);
  H5Gclose(group);
  hdf5::attribute(file_, path_, g, "parent", cell.lineage.parent);
  hdf5::attribute(file_, path_, g, "birth_time", cell.lineage.birth_time);
  hdf5::attribute(file_, path_, g, "generation", cell.lineage.generation);
  hdf5::attribute(file_, path_, g, "founder", cell.lineage.founder);
  hdf5::attribute(file_, path_, g, "birth_volume", cell.lineage.birth_volume);
  create_mesh(cell, 0, g);
}

void TrajectoryWriter::create_mesh(const CellTopology& cell, int mesh, const std::string& g) {
  hdf5::attribute(file_, path_, g, "first_frame", frames_);
  hdf5::write(file_, path_, g + "/triangles", cell.triangles, {cell.triangles.size() / 3, 3});
  hdf5::write(file_, path_, g + "/surface_triangles", cell.surface_triangles, {cell.surface_triangles.size() / 3, 3});
  const auto n = static_cast<hsize_t>(cell.num_vertices), m = static_cast<hsize_t>(cell.num_surface_points);
  written_.push_back({cell, frames_, 0, mesh, g});
  CellDatasets d{written_.size() - 1,
                 extendible(file_, path_, g + "/positions", {n, 3}, H5T_NATIVE_DOUBLE),
                 extendible(file_, path_, g + "/velocities", {n, 3}, H5T_NATIVE_DOUBLE),
                 extendible(file_, path_, g + "/scalars", {kScalars}, H5T_NATIVE_DOUBLE),
                 extendible(file_, path_, g + "/surface_positions", {m, 3}, H5T_NATIVE_DOUBLE),
                 extendible(file_, path_, g + "/surface_velocities", {m, 3}, H5T_NATIVE_DOUBLE)};
  cells_[cell.id] = d;
}

void TrajectoryWriter::close_datasets() {
  for (const auto& [id, d] : cells_)
    for (hid_t set : {d.positions, d.velocities, d.scalars, d.surface_positions, d.surface_velocities}) H5Dclose(set);
  H5Dclose(statistics_);
  H5Dclose(time_);
}

TrajectoryWriter::~TrajectoryWriter() {
  if (failed_) return;  // closing would flush the failed frame's metadata: see kHdf5ExitHandler
  close_datasets();
  if (file_ >= 0) H5Fclose(file_);
}

void TrajectoryWriter::prepare(const std::vector<CellTopology>& living) {
  std::vector<const CellTopology*> born, remeshed;
  for (const CellTopology& cell : living) {
    if (cell.id < 0) fail(path_, "a cell needs an id to be added to the file");
    const auto found = cells_.find(cell.id);
    if (found == cells_.end())
      born.push_back(&cell);
    else if (written_[found->second.written].topology.triangles != cell.triangles)
      remeshed.push_back(&cell);
  }
  if (born.empty() && remeshed.empty()) return;
  if (failed_) fail(path_, "an earlier frame could not be written; the file is closed to further frames");
  // Closing leaves a complete file (every frame so far); a reader opening it meanwhile sees that.
  close_datasets();
  if (H5Fclose(file_) < 0) {
    a_write_failed = true;
    failed_ = true;
    throw TrajectoryWriteError(path_ + ": cannot close the file to add cells");
  }
  open_for_swmr(false, {});
  for (const CellTopology* cell : born) create_cell(*cell);
  for (const CellTopology* cell : remeshed) {
    CellDatasets& old = cells_.at(cell->id);
    for (hid_t set : {old.positions, old.velocities, old.scalars, old.surface_positions, old.surface_velocities})
      H5Dclose(set);
    const int mesh = written_[old.written].mesh + 1;
    const std::string g = "/cells/" + std::to_string(cell->id) + "/mesh_" + std::to_string(mesh);
    const hid_t group = H5Gcreate2(file_, g.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (group < 0) fail(path_, "cannot create group " + g);
    H5Gclose(group);
    create_mesh(*cell, mesh, g);
  }
  if (H5Fstart_swmr_write(file_) < 0) {
    a_write_failed = true;
    failed_ = true;
    throw TrajectoryWriteError(path_ + ": cannot restart SWMR writing after adding cells");
  }
}

void TrajectoryWriter::append(const TrajectoryFrame& frame, const std::vector<double>& statistics) {
  std::vector<CellDatasets*> sets;
  for (std::size_t c = 0; c < frame.cells.size(); ++c) {
    const CellFrame& cf = frame.cells[c];
    const std::int64_t id = cf.id >= 0 ? cf.id : static_cast<std::int64_t>(c);
    const auto found = cells_.find(id);
    if (found == cells_.end()) fail(path_, "frame has cell " + std::to_string(id) + ", which is not in the file");
    CellDatasets& d = found->second;
    const WrittenCell& written = written_[d.written];
    if (written.first_frame + written.rows != frames_)
      fail(path_, "cell " + std::to_string(id) + " missed a frame: a cell that has ended cannot come back");
    const auto& topology = written.topology;
    const std::size_t n = 3 * std::size_t(topology.num_vertices), m = 3 * std::size_t(topology.num_surface_points);
    if (cf.positions.size() != n || cf.velocities.size() != n || cf.surface_positions.size() != m ||
        cf.surface_velocities.size() != m)
      fail(path_, "frame has the wrong vertex count");
    sets.push_back(&d);
  }
  std::vector<double> stats(kStatistics, 0.0);
  std::copy_n(statistics.begin(), std::min<std::size_t>(kStatistics, statistics.size()), stats.begin());
  if (failed_) fail(path_, "an earlier frame could not be written; the file is closed to further frames");
  failed_ = true;  // until this frame is complete
  errno = 0;
  // Cell data first, time last: a reader that sees a time sees its whole frame.
  for (std::size_t c = 0; c < frame.cells.size(); ++c) {
    const CellFrame& cf = frame.cells[c];
    const CellDatasets& d = *sets[c];
    const int row = written_[d.written].rows;
    append_row(path_, d.positions, row, frames_, cf.positions.data(), H5T_NATIVE_DOUBLE);
    append_row(path_, d.velocities, row, frames_, cf.velocities.data(), H5T_NATIVE_DOUBLE);
    const double scalars[kScalars] = {cf.pressure, cf.volume,          cf.area,           cf.energy,
                                      cf.adhesion_energy, cf.contact_area, cf.remeshed_aspect};
    append_row(path_, d.scalars, row, frames_, scalars, H5T_NATIVE_DOUBLE);
    append_row(path_, d.surface_positions, row, frames_, cf.surface_positions.data(), H5T_NATIVE_DOUBLE);
    append_row(path_, d.surface_velocities, row, frames_, cf.surface_velocities.data(), H5T_NATIVE_DOUBLE);
  }
  append_row(path_, statistics_, frames_, frames_, stats.data(), H5T_NATIVE_DOUBLE);
  append_row(path_, time_, frames_, frames_, &frame.time, H5T_NATIVE_DOUBLE);
  for (CellDatasets* d : sets) ++written_[d->written].rows;
  failed_ = false;
  ++frames_;
}

namespace {

struct ReadFile {
  hid_t id;
  explicit ReadFile(const std::string& path) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    // SWMR reading (a file still being written, or left by a killed run) retries a metadata
    // read whose checksum fails, 100 times by default for every object: on a damaged file
    // that is minutes per open. A closed file opens without it; otherwise few retries.
    // Without a file lock, like the writer: a reader must never block a run's writer, and
    // HDF5 refuses to open a file twice in one process with different locking.
    const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_file_locking(fapl, false, true);
    id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl);
    if (id < 0) {
      H5Pset_metadata_read_attempts(fapl, 4);
      id = H5Fopen(path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, fapl);
    }
    H5Pclose(fapl);
    if (id < 0) fail(path, "cannot open as an HDF5 file");
  }
  ~ReadFile() { H5Fclose(id); }
};

// A dataset of a trajectory: missing means another kind of file, unreadable a damaged one.
hid_t open_dataset(const std::string& path, hid_t file, const std::string& name) {
  const htri_t exists = H5Lexists(file, name.c_str(), H5P_DEFAULT);
  if (exists == 0) fail(path, "not an activesurf trajectory (no dataset " + name + ")");
  const hid_t set = exists > 0 ? H5Dopen2(file, name.c_str(), H5P_DEFAULT) : -1;
  if (set < 0) fail(path, "is damaged: cannot read " + name);
  return set;
}

std::vector<hsize_t> dims_of(hid_t set) {
  const hid_t space = H5Dget_space(set);
  std::vector<hsize_t> d(H5Sget_simple_extent_ndims(space));
  H5Sget_simple_extent_dims(space, d.data(), nullptr);
  H5Sclose(space);
  return d;
}

std::vector<double> read_row(const std::string& path, hid_t file, const std::string& name, int frame) {
  const hid_t set = open_dataset(path, file, name);
  auto dims = dims_of(set);
  std::vector<hsize_t> start(dims.size(), 0), count = dims;
  start[0] = static_cast<hsize_t>(frame);
  count[0] = 1;
  hsize_t n = 1;
  for (std::size_t k = 1; k < dims.size(); ++k) n *= dims[k];
  std::vector<double> out(n);
  const hid_t space = H5Dget_space(set);
  H5Sselect_hyperslab(space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  const hid_t mem = H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr);
  const herr_t status = H5Dread(set, H5T_NATIVE_DOUBLE, mem, space, H5P_DEFAULT, out.data());
  H5Sclose(mem);
  H5Sclose(space);
  H5Dclose(set);
  if (status < 0) fail(path, "cannot read " + name);
  return out;
}

std::vector<int> read_triangles(const std::string& path, hid_t file, const std::string& name) {
  const hid_t set = open_dataset(path, file, name);
  const auto dims = dims_of(set);
  std::vector<int> out(dims.at(0) * 3);
  const herr_t status = H5Dread(set, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Dclose(set);
  if (status < 0) fail(path, "cannot read " + name);
  return out;
}

// A group attribute, or `fallback` when absent (files written before cells could divide).
template <class T>
T attribute_or(hid_t group, const char* name, T fallback, hid_t type) {
  if (H5Aexists(group, name) <= 0) return fallback;
  const hid_t attr = H5Aopen(group, name, H5P_DEFAULT);
  T value = fallback;
  if (attr >= 0 && H5Aread(attr, type, &value) < 0) value = fallback;
  if (attr >= 0) H5Aclose(attr);
  return value;
}

// The ids of the groups under /cells, increasing.
std::vector<std::int64_t> cell_ids(const std::string& path, hid_t file) {
  if (H5Lexists(file, "/cells", H5P_DEFAULT) <= 0) fail(path, "not an activesurf trajectory (no /cells)");
  std::vector<std::int64_t> ids;
  auto collect = [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
    char* end = nullptr;
    const long long id = std::strtoll(name, &end, 10);
    if (end != name && *end == '\0') static_cast<std::vector<std::int64_t>*>(data)->push_back(id);
    return 0;
  };
  hsize_t index = 0;
  if (H5Literate_by_name(file, "/cells", H5_INDEX_NAME, H5_ITER_NATIVE, &index, collect, &ids, H5P_DEFAULT) < 0)
    fail(path, "is damaged: cannot read /cells");
  std::sort(ids.begin(), ids.end());
  return ids;
}

// The number of complete frames (their times are written last).
int frame_count(const std::string& path, hid_t file) {
  const hid_t set = open_dataset(path, file, "/time");
  const auto d = dims_of(set);
  H5Dclose(set);
  return static_cast<int>(d.at(0));
}

// The groups holding a cell's stretches, in order: the cell's own group (its first mesh),
// then mesh_1, mesh_2, ... (its remeshes).
std::vector<std::string> stretch_groups(hid_t file, const std::string& cell_group) {
  std::vector<std::string> out{cell_group};
  for (int k = 1;; ++k) {
    const std::string g = cell_group + "/mesh_" + std::to_string(k);
    if (H5Lexists(file, g.c_str(), H5P_DEFAULT) <= 0) return out;
    out.push_back(g);
  }
}

}  // namespace

int trajectory_frame_count(const std::string& path) {
  const ReadFile f(path);
  return frame_count(path, f.id);
}

TrajectoryFrame read_trajectory_frame(const std::string& path, int frame) {
  const ReadFile f(path);
  const int count = frame_count(path, f.id);
  const int requested = frame;
  if (frame < 0) frame += count;
  if (frame < 0 || frame >= count)
    fail(path, "has " + std::to_string(count) + " frames (0 to " + std::to_string(count - 1) + ", or -1 to -" +
                   std::to_string(count) + " from the end); frame " + std::to_string(requested) + " does not exist");
  TrajectoryFrame out;
  out.time = read_row(path, f.id, "/time", frame).at(0);
  out.statistics = read_row(path, f.id, "/statistics", frame);
  for (const std::int64_t id : cell_ids(path, f.id)) {
    const std::string cell_group = "/cells/" + std::to_string(id);
    CellFrame cf;
    cf.id = id;
    // The stretch (mesh) of the cell that holds the frame, if any: it lives in frames
    // first .. first + rows - 1 there (a row of an unfinished last frame, beyond the
    // complete frames, is never asked for).
    std::string g;
    int row = -1;
    for (const std::string& stretch : stretch_groups(f.id, cell_group)) {
      const hid_t group = H5Gopen2(f.id, stretch.c_str(), H5P_DEFAULT);
      if (group < 0) fail(path, "is damaged: cannot read " + stretch);
      const int first = attribute_or<int>(group, "first_frame", 0, H5T_NATIVE_INT);
      if (stretch == cell_group) {
        cf.lineage.parent = attribute_or<std::int64_t>(group, "parent", -1, H5T_NATIVE_INT64);
        cf.lineage.birth_time = attribute_or<double>(group, "birth_time", 0.0, H5T_NATIVE_DOUBLE);
        cf.lineage.generation = attribute_or<int>(group, "generation", 0, H5T_NATIVE_INT);
        cf.lineage.founder = attribute_or<int>(group, "founder", static_cast<int>(id), H5T_NATIVE_INT);
        cf.lineage.birth_volume = attribute_or<double>(group, "birth_volume", 0.0, H5T_NATIVE_DOUBLE);
      }
      H5Gclose(group);
      const hid_t scalars = open_dataset(path, f.id, stretch + "/scalars");
      const int rows = static_cast<int>(dims_of(scalars).at(0));
      H5Dclose(scalars);
      if (frame >= first && frame < first + rows) g = stretch, row = frame - first;
    }
    if (row < 0) continue;
    cf.triangles = read_triangles(path, f.id, g + "/triangles");
    cf.positions = read_row(path, f.id, g + "/positions", row);
    cf.velocities = read_row(path, f.id, g + "/velocities", row);
    // Files written before issue 12 have no limit-surface datasets: read what is there.
    if (H5Lexists(f.id, (g + "/surface_positions").c_str(), H5P_DEFAULT) > 0) {
      cf.surface_positions = read_row(path, f.id, g + "/surface_positions", row);
      cf.surface_velocities = read_row(path, f.id, g + "/surface_velocities", row);
    }
    const auto s = read_row(path, f.id, g + "/scalars", row);
    cf.pressure = s.at(0), cf.volume = s.at(1), cf.area = s.at(2), cf.energy = s.at(3);
    cf.adhesion_energy = s.at(4), cf.contact_area = s.at(5);
    cf.remeshed_aspect = s.size() > 6 ? s[6] : 0.0;
    out.cells.push_back(std::move(cf));
  }
  if (out.cells.empty()) fail(path, "not an activesurf trajectory (no cells)");
  return out;
}

}  // namespace activesurf
