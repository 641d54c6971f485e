#include "io/hdf5_file.hpp"

#include <stdexcept>

namespace activesurf {
namespace {

std::string parent_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == 0 || slash == std::string::npos ? "/" : path.substr(0, slash);
}

template <typename T>
void write_dataset(hid_t file, const std::string& file_path, const std::string& path, const std::vector<T>& data,
                   const std::vector<hsize_t>& dims, hid_t type) {
  hsize_t count = 1;
  for (auto d : dims) count *= d;
  if (count != data.size()) throw std::logic_error(path + ": data size does not match dimensions");
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t set = H5Dcreate2(file, path.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = set < 0 ? -1 : H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  if (set >= 0) H5Dclose(set);
  H5Sclose(space);
  if (status < 0) throw std::runtime_error(file_path + ": cannot write dataset " + path);
}

// A scalar attribute of HDF5 type `type` (its value at `value`).
void write_attribute(hid_t file, const std::string& file_path, const std::string& object, const std::string& name,
                     hid_t type, const void* value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate_by_name(file, object.c_str(), name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT,
                                       H5P_DEFAULT);
  const herr_t status = attr < 0 ? -1 : H5Awrite(attr, type, value);
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  if (status < 0) throw std::runtime_error(file_path + ": cannot write attribute " + object + "@" + name);
}

}  // namespace

namespace hdf5 {

void write(hid_t file, const std::string& file_path, const std::string& dataset, const std::vector<double>& data,
           const std::vector<hsize_t>& dims) {
  write_dataset(file, file_path, dataset, data, dims, H5T_NATIVE_DOUBLE);
}

void write(hid_t file, const std::string& file_path, const std::string& dataset, const std::vector<int>& data,
           const std::vector<hsize_t>& dims) {
  write_dataset(file, file_path, dataset, data, dims, H5T_NATIVE_INT);
}

void attribute(hid_t file, const std::string& file_path, const std::string& object, const std::string& name,
               const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  try {
    write_attribute(file, file_path, object, name, type, value.c_str());
  } catch (...) {
    H5Tclose(type);
    throw;
  }
  H5Tclose(type);
}

void attribute(hid_t file, const std::string& file_path, const std::string& object, const std::string& name,
               double value) {
  write_attribute(file, file_path, object, name, H5T_NATIVE_DOUBLE, &value);
}

void attribute(hid_t file, const std::string& file_path, const std::string& object, const std::string& name,
               int value) {
  write_attribute(file, file_path, object, name, H5T_NATIVE_INT, &value);
}

void attribute(hid_t file, const std::string& file_path, const std::string& object, const std::string& name,
               std::int64_t value) {
  write_attribute(file, file_path, object, name, H5T_NATIVE_INT64, &value);
}

}  // namespace hdf5

Hdf5File Hdf5File::create(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by us, once
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (id < 0) throw std::runtime_error(path + ": cannot create HDF5 file");
  return Hdf5File(id, path);
}

Hdf5File::~Hdf5File() {
  if (id_ >= 0) H5Fclose(id_);
}

void Hdf5File::ensure_group(const std::string& group) {
  if (group == "/" || H5Lexists(id_, group.c_str(), H5P_DEFAULT) > 0) return;
  ensure_group(parent_of(group));
  const hid_t g = H5Gcreate2(id_, group.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) throw std::runtime_error(path_ + ": cannot create group " + group);
  H5Gclose(g);
}

void Hdf5File::write(const std::string& path, const std::vector<double>& data, const std::vector<hsize_t>& dims) {
  ensure_group(parent_of(path));
  hdf5::write(id_, path_, path, data, dims);
}

void Hdf5File::write(const std::string& path, const std::vector<int>& data, const std::vector<hsize_t>& dims) {
  ensure_group(parent_of(path));
  hdf5::write(id_, path_, path, data, dims);
}

void Hdf5File::attribute(const std::string& object, const std::string& name, const std::string& value) {
  ensure_group(object);
  hdf5::attribute(id_, path_, object, name, value);
}

void Hdf5File::attribute(const std::string& object, const std::string& name, double value) {
  ensure_group(object);
  hdf5::attribute(id_, path_, object, name, value);
}

void Hdf5File::flush() {
  if (H5Fflush(id_, H5F_SCOPE_GLOBAL) < 0) throw std::runtime_error(path_ + ": cannot flush");
}

}  // namespace activesurf
