#pragma once
#include <string>
#include <vector>

namespace activesurf {

// Writes the XDMF sidecar of a trajectory file so ParaView opens it: a temporal collection
// with, per frame and cell, the control mesh (triangles) with positions and velocities
// taken as hyperslabs of the HDF5 datasets. Written to a temporary file and renamed, so a
// reader never sees half a file.
void write_xdmf(const std::string& xdmf_path, const std::string& h5_path, const std::vector<double>& times,
                const std::vector<int>& vertices_per_cell, const std::vector<int>& triangles_per_cell);

}  // namespace activesurf
