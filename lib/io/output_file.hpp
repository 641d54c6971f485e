#pragma once
#include <string>
#include <vector>

namespace activesurf {

// Checks, before anything runs, that `path` can be written without destroying data: its
// directory exists and is writable, it is not a directory, it is none of `inputs` (refused
// even with `overwrite`), and an existing file is replaced only with `overwrite`. `role`
// names the file in the message ("the trajectory", "its XDMF sidecar"). Throws
// std::runtime_error with one line naming the path and the reason.
void check_output_file(const std::string& path, const std::vector<std::string>& inputs, bool overwrite,
                       const std::string& role = "the output");

}  // namespace activesurf
