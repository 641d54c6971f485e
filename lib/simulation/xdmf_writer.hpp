#pragma once
#include <string>
#include <vector>

#include "io/trajectory_file.hpp"

namespace activesurf {

// Writes the XDMF sidecar of a trajectory file so ParaView opens it: a temporal collection
// with, per frame and living cell (a cell's rows: WrittenCell), the limit surface as simulated ("cell <id>": the tessellation
// of the intersection guard) and the control mesh ("cell <id> control mesh"), each with its
// positions and velocities taken as hyperslabs of the HDF5 datasets. Written to a temporary file and renamed, so a
// reader never sees half a file; a failed write throws TrajectoryWriteError (naming the
// reason) and leaves the previous sidecar in place.
void write_xdmf(const std::string& xdmf_path, const std::string& h5_path, const std::vector<double>& times,
                const std::vector<TrajectoryWriter::WrittenCell>& cells);

// The sidecar beside a trajectory: run.h5 -> run.xdmf (any other name gets ".xdmf" appended).
std::string xdmf_sidecar_path(const std::string& h5_path);

// check_output_file for a trajectory and its sidecar (which is replaced with it and only
// must not be an input).
void check_trajectory_output(const std::string& h5_path, const std::vector<std::string>& inputs, bool overwrite);

}  // namespace activesurf
