#include "simulation/output_path.hpp"

#include <unistd.h>

#include <filesystem>
#include <stdexcept>

#include "simulation/xdmf_writer.hpp"

namespace activesurf {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw std::runtime_error(path + ": cannot write the trajectory here: " + why);
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code error;
  return fs::equivalent(a, b, error) && !error;
}

void check_one(const std::string& path, const std::string& role, const std::vector<std::string>& inputs,
               bool overwrite) {
  const fs::path dir = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  std::error_code error;
  const fs::file_status d = fs::status(dir, error);
  if (!fs::exists(d)) refuse(path, "no such directory '" + dir.string() + "'");
  if (!fs::is_directory(d)) refuse(path, "'" + dir.string() + "' is not a directory");
  if (access(dir.c_str(), W_OK | X_OK) != 0) refuse(path, "no permission to write in '" + dir.string() + "'");
  const fs::file_status f = fs::status(path, error);
  if (!fs::exists(f)) return;
  if (fs::is_directory(f)) refuse(path, "it is a directory");
  for (const std::string& input : inputs)
    if (!input.empty() && same_file(path, input))
      refuse(path, role + " would overwrite the input file '" + input + "' (choose another --output)");
  if (!overwrite)
    refuse(path, role + " exists (pass --force to replace it, or choose another --output)");
  if (access(path.c_str(), W_OK) != 0) refuse(path, "no permission to replace the existing file");
}

}  // namespace

void check_output_path(const std::string& output, const std::vector<std::string>& inputs, bool overwrite) {
  if (output.empty()) throw std::runtime_error("output: no trajectory file given");
  check_one(output, "the trajectory", inputs, overwrite);
  // The sidecar is replaced with the trajectory; it only must not be an input.
  check_one(xdmf_sidecar_path(output), "its XDMF sidecar", inputs, true);
}

}  // namespace activesurf
