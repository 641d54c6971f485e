#pragma once
#include <span>
#include <vector>

#include "assembly/sparse_pattern.hpp"
#include "subdivision/basis_table.hpp"

namespace activesurf {

// The sparsity of one cell's own diagonal block, in cell-local dofs (x, y, z of every control
// vertex, then the pressure when it is a dof), and where every element's 3 x 3 vertex blocks
// land in it. Vertex a couples to every vertex sharing an element patch with it (its first
// three rings); the pressure row and column are full. The three rows of a vertex have the same
// columns, so an element block is found by one offset per control pair:
//   entry (3 a + k, 3 b + l) of controls i, j of element e (a = controls(e)[i], b = ...[j])
//   sits at  row_start(3 a + k) + slot(e, i, j) + l.
// It depends on the topology only: cells with the same mesh share one (MechanicsSystem).
class CellPattern {
 public:
  CellPattern(const BasisTable& table, bool pressure_dof);

  const SparsePattern& pattern() const { return pattern_; }
  int num_vertices() const { return num_vertices_; }
  bool has_pressure() const { return has_pressure_; }
  int size() const { return pattern_.size; }
  sunindextype nnz() const { return pattern_.nnz(); }

  sunindextype row_start(int row) const { return pattern_.row_ptr[row]; }
  int slot(int e, int i, int j) const { return slots_[element_start_[e] + i * element_size(e) + j]; }
  // The pressure is the last column of every vertex row, and its row holds every column.
  sunindextype pressure_column(int row) const { return pattern_.row_ptr[row + 1] - 1; }
  sunindextype pressure_row(int col) const { return pattern_.row_ptr[3 * num_vertices_] + col; }
  // The elements whose patch holds vertex a (their controls include it).
  std::span<const int> elements_of_vertex(int a) const {
    return {vertex_elements_.data() + vertex_element_start_[a],
            static_cast<std::size_t>(vertex_element_start_[a + 1] - vertex_element_start_[a])};
  }

 private:
  int element_size(int e) const { return controls_per_element_[e]; }
  SparsePattern pattern_;
  int num_vertices_ = 0;
  bool has_pressure_ = false;
  std::vector<int> controls_per_element_;
  std::vector<std::size_t> element_start_;
  std::vector<int> slots_;
  std::vector<int> vertex_element_start_, vertex_elements_;
};

}  // namespace activesurf
