#pragma once
#include <string>
#include <vector>

namespace activesurf {

// Checks, before anything runs, that a trajectory can be written to `output` (and its XDMF
// sidecar beside it) without destroying data: the directory exists and is writable, the path
// is not a directory, neither file is one of `inputs` (the scenario, the restart source —
// refused even with `overwrite`), and an existing file is replaced only with `overwrite`.
// Throws std::runtime_error with one line naming the path and the reason.
void check_output_path(const std::string& output, const std::vector<std::string>& inputs, bool overwrite);

}  // namespace activesurf
