#pragma once
#include <Eigen/Dense>
#include <span>
#include <vector>

#include "mesh/triangle_mesh.hpp"
#include "subdivision/quadrature.hpp"

namespace activesurf {

// Loop basis data at every quadrature point of every element of one mesh topology.
// It depends only on connectivity and the rule, so it is built once and shared by all
// configurations (and all cells) with that topology.
//
// For element e with K = controls(e).size() control vertices and quadrature point q,
// shape(e, q) points to 6*K doubles: for control a, the six numbers
// (B_a, B_a,1, B_a,2, B_a,11, B_a,12, B_a,22) at that point (column-major 6 x K).
class BasisTable {
 public:
  // Validates the mesh for Loop patches (validate_loop_patches) and throws MeshError.
  BasisTable(const TriangleMesh& mesh, QuadratureRule rule);

  const QuadratureRule& rule() const { return rule_; }
  int num_elements() const { return static_cast<int>(control_offset_.size()) - 1; }
  int num_points() const { return rule_.size(); }

  std::span<const int> controls(int e) const {
    return {controls_.data() + control_offset_[e],
            static_cast<std::size_t>(control_offset_[e + 1] - control_offset_[e])};
  }
  const double* shape(int e, int q) const {
    const int K = control_offset_[e + 1] - control_offset_[e];
    return shape_.data() + shape_offset_[e] + static_cast<std::size_t>(6 * K) * q;
  }
  Eigen::Map<const Eigen::Matrix<double, 6, Eigen::Dynamic>> shape_matrix(int e, int q) const {
    return {shape(e, q), 6, control_offset_[e + 1] - control_offset_[e]};
  }
  int max_controls() const { return max_controls_; }

 private:
  QuadratureRule rule_;
  std::vector<int> control_offset_;
  std::vector<int> controls_;
  std::vector<std::size_t> shape_offset_;
  std::vector<double> shape_;
  int max_controls_ = 0;
};

}  // namespace activesurf
