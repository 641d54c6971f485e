#pragma once
#include <stdexcept>
#include <string>

namespace activesurf {

// Thrown for any control mesh that cannot carry a Loop-subdivision surface; the message
// names the offending vertex, edge or triangle so the user can find it.
class MeshError : public std::runtime_error {
 public:
  explicit MeshError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace activesurf
