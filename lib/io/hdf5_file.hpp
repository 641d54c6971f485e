#pragma once
#include <hdf5.h>

#include <string>
#include <vector>

namespace activesurf {

// A small RAII layer over the HDF5 C API for what activesurf writes: groups, 1-D/2-D double
// and int datasets, and scalar/string attributes. Errors throw std::runtime_error naming
// the file and object. flush() makes everything written so far durable, so a run killed
// later leaves a readable file.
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
