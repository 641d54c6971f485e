#include "simulation/xdmf_writer.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "io/output_file.hpp"

namespace activesurf {
namespace {

std::string slab(const std::string& h5, const std::string& dataset, int frame, int frames, int n) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "<DataItem ItemType=\"HyperSlab\" Dimensions=\"%d 3\" Type=\"HyperSlab\">"
                "<DataItem Dimensions=\"3 3\" Format=\"XML\">%d 0 0 1 1 1 1 %d 3</DataItem>"
                "<DataItem Dimensions=\"%d %d 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">%s:%s</DataItem>"
                "</DataItem>",
                n, frame, n, frames, n, h5.c_str(), dataset.c_str());
  return buf;
}

}  // namespace

void write_xdmf(const std::string& xdmf_path, const std::string& h5_path, const std::vector<double>& times,
                const std::vector<TrajectoryWriter::WrittenCell>& cells) {
  const std::string h5 = std::filesystem::path(h5_path).filename().string();  // relative to the sidecar
  const std::string tmp = xdmf_path + ".tmp";
  // Written beside and renamed into place only when complete: a failed write (full disk)
  // leaves the previous sidecar, which describes the frames before this one.
  auto failed = [&](const char* what) {
    const int error = errno;
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw TrajectoryWriteError(xdmf_path + ": cannot " + what + " the XDMF sidecar" +
                               (error != 0 ? std::string(" (") + std::strerror(error) + ")" : std::string()));
  };
  errno = 0;
  {
    std::ofstream out(tmp);
    if (!out) failed("create");
    const int frames = static_cast<int>(times.size());
    auto grid = [&](const std::string& name, const std::string& prefix, int points, int triangles, int row, int rows,
                    const std::string& group) {
      out << "<Grid Name=\"" << name << "\" GridType=\"Uniform\">\n"
          << "<Topology TopologyType=\"Triangle\" NumberOfElements=\"" << triangles << "\">"
          << "<DataItem Dimensions=\"" << triangles << " 3\" NumberType=\"Int\" Format=\"HDF\">" << h5 << ":" << group
          << "/" << prefix << "triangles</DataItem></Topology>\n"
          << "<Geometry GeometryType=\"XYZ\">" << slab(h5, group + "/" + prefix + "positions", row, rows, points)
          << "</Geometry>\n"
          << "<Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">"
          << slab(h5, group + "/" + prefix + "velocities", row, rows, points) << "</Attribute>\n</Grid>\n";
    };
    out << "<?xml version=\"1.0\"?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
        << "<Grid Name=\"trajectory\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (int f = 0; f < frames; ++f) {
      out << "<Grid Name=\"frame " << f << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
          << "<Time Value=\"" << times[f] << "\"/>\n";
      for (const auto& cell : cells) {
        const int row = f - cell.first_frame;
        if (row < 0 || row >= cell.rows) continue;  // not alive at frame f
        const auto& t = cell.topology;
        const std::string name = "cell " + std::to_string(t.id);
        grid(name, "surface_", t.num_surface_points, static_cast<int>(t.surface_triangles.size() / 3), row, cell.rows,
             cell.group);
        grid(name + " control mesh", "", t.num_vertices, static_cast<int>(t.triangles.size() / 3), row, cell.rows,
             cell.group);
      }
      out << "</Grid>\n";
    }
    out << "</Grid>\n</Domain>\n</Xdmf>\n";
    out.close();
    if (!out) failed("write");
  }
  std::error_code renamed;
  std::filesystem::rename(tmp, xdmf_path, renamed);
  if (renamed) {
    errno = renamed.value();
    failed("replace");
  }
}

std::string xdmf_sidecar_path(const std::string& h5_path) {
  const bool h5 = h5_path.size() > 3 && h5_path.compare(h5_path.size() - 3, 3, ".h5") == 0;
  return (h5 ? h5_path.substr(0, h5_path.size() - 3) : h5_path) + ".xdmf";
}

void check_trajectory_output(const std::string& h5_path, const std::vector<std::string>& inputs, bool overwrite) {
  check_output_file(h5_path, inputs, overwrite, "the trajectory");
  check_output_file(xdmf_sidecar_path(h5_path), inputs, true, "its XDMF sidecar");
}

}  // namespace activesurf
