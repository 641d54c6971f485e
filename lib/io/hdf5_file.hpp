#pragma once
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace activesurf {

// The HDF5 layer every activesurf file is written through: whole datasets and scalar
// attributes on an open file, errors thrown as std::runtime_error naming the file
// (`file_path`) and the object. Hdf5File (the study files) and TrajectoryWriter (SWMR
// trajectories, which manage their own file and extendible datasets) both use these.
namespace hdf5 {
void write(hid_t file, const std::string& file_path, const std::string& dataset, const std::vector<double>& data,
           const std::vector<hsize_t>& dims);
void write(hid_t file, const std::string& file_path, const std::string& dataset, const std::vector<int>& data,
           const std::vector<hsize_t>& dims);
// An attribute `name` on the object (group or dataset) at absolute path `object`.
void attribute(hid_t file, const std::string& file_path, const std::string& object, const std::string& name,
               const std::string& value);
void attribute(hid_t file, const std::string& file_path, const std::string& object, const std::string& name,
               double value);
void attribute(hid_t file, const std::string& file_path, const std::string& object, const std::string& name,
               int value);
void attribute(hid_t file, const std::string& file_path, const std::string& object, const std::string& name,
               std::int64_t value);
}  // namespace hdf5

// A small RAII file for what the study drivers write: groups, 1-D/2-D double and int
// datasets, and scalar/string attributes. flush() makes everything written so far durable,
// so a run killed later leaves a readable file.
class Hdf5File {
 public:
  static Hdf5File create(const std::string& path);  // truncates
  ~Hdf5File();
  Hdf5File(Hdf5File&& other) noexcept : id_(other.id_), path_(std::move(other.path_)) { other.id_ = -1; }
  Hdf5File(const Hdf5File&) = delete;
  Hdf5File& operator=(const Hdf5File&) = delete;

  // Paths are absolute within the file ("/level_3/positions"); groups are created on demand.
  void write(const std::string& path, const std::vector<double>& data, const std::vector<hsize_t>& dims);
  void write(const std::string& path, const std::vector<int>& data, const std::vector<hsize_t>& dims);
  void attribute(const std::string& object, const std::string& name, const std::string& value);
  void attribute(const std::string& object, const std::string& name, double value);
  void flush();
  const std::string& path() const { return path_; }

 private:
  Hdf5File(hid_t id, std::string path) : id_(id), path_(std::move(path)) {}
  void ensure_group(const std::string& group);
  hid_t id_;
  std::string path_;
};

}  // namespace activesurf
