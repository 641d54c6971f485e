#include "simulation/xdmf_writer.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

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
                const std::vector<int>& vertices_per_cell, const std::vector<int>& triangles_per_cell) {
  const std::string h5 = std::filesystem::path(h5_path).filename().string();  // relative to the sidecar
  const std::string tmp = xdmf_path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error(xdmf_path + ": cannot write XDMF sidecar");
    const int frames = static_cast<int>(times.size());
    out << "<?xml version=\"1.0\"?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
        << "<Grid Name=\"trajectory\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (int f = 0; f < frames; ++f) {
      out << "<Grid Name=\"frame " << f << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
          << "<Time Value=\"" << times[f] << "\"/>\n";
      for (std::size_t c = 0; c < vertices_per_cell.size(); ++c) {
        const int n = vertices_per_cell[c], t = triangles_per_cell[c];
        const std::string g = "/cells/" + std::to_string(c);
        out << "<Grid Name=\"cell " << c << "\" GridType=\"Uniform\">\n"
            << "<Topology TopologyType=\"Triangle\" NumberOfElements=\"" << t << "\">"
            << "<DataItem Dimensions=\"" << t << " 3\" NumberType=\"Int\" Format=\"HDF\">" << h5 << ":" << g
            << "/triangles</DataItem></Topology>\n"
            << "<Geometry GeometryType=\"XYZ\">" << slab(h5, g + "/positions", f, frames, n) << "</Geometry>\n"
            << "<Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">"
            << slab(h5, g + "/velocities", f, frames, n) << "</Attribute>\n</Grid>\n";
      }
      out << "</Grid>\n";
    }
    out << "</Grid>\n</Domain>\n</Xdmf>\n";
  }
  std::filesystem::rename(tmp, xdmf_path);
}

}  // namespace activesurf
