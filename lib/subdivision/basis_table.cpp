#include "subdivision/basis_table.hpp"

#include <algorithm>

#include "mesh/mesh_validation.hpp"
#include "subdivision/loop_patch.hpp"

namespace activesurf {

BasisTable::BasisTable(const TriangleMesh& mesh, QuadratureRule rule) : rule_(std::move(rule)) {
  validate_loop_patches(mesh);
  const int ne = mesh.num_triangles();
  control_offset_.reserve(ne + 1);
  shape_offset_.reserve(ne);
  control_offset_.push_back(0);
  shape_.reserve(static_cast<std::size_t>(ne) * rule_.size() * 6 * 12);
  for (int e = 0; e < ne; ++e) {
    const LoopPatch patch(mesh, e);
    const auto& c = patch.controls();
    controls_.insert(controls_.end(), c.begin(), c.end());
    control_offset_.push_back(static_cast<int>(controls_.size()));
    max_controls_ = std::max(max_controls_, static_cast<int>(c.size()));
    shape_offset_.push_back(shape_.size());
    for (int q = 0; q < rule_.size(); ++q) {
      const PatchShape s = patch.evaluate(rule_.points[q]);
      shape_.insert(shape_.end(), s.data(), s.data() + s.size());
    }
  }
}

}  // namespace activesurf
