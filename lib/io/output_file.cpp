#include "io/output_file.hpp"

#include <unistd.h>

#include <filesystem>
#include <stdexcept>

namespace activesurf {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw std::runtime_error(path + ": cannot write here: " + why);
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code error;
  return fs::equivalent(a, b, error) && !error;
}

}  // namespace

void check_output_file(const std::string& path, const std::vector<std::string>& inputs, bool overwrite,
                       const std::string& role) {
  if (path.empty()) throw std::runtime_error("no output file given");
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
  if (!overwrite) refuse(path, role + " exists (pass --force to replace it, or choose another --output)");
  if (access(path.c_str(), W_OK) != 0) refuse(path, "no permission to replace the existing file");
}

}  // namespace activesurf
