#pragma once
#include <memory>
#include <vector>

#include "assembly/cell_pattern.hpp"
#include "assembly/layout.hpp"

namespace activesurf {

// The coupling of two cells I < J (adhesion): 3 x 3 vertex blocks H((a, k), (b, l)) between
// vertices a of I and b of J, stored by rows of I (vertex CSR, columns sorted); the (J, I)
// block is its transpose (the pair terms are energies, so their Hessian is symmetric).
// A self-coupling block (I = J: a cell's surface repelling itself) holds vertex pairs of one
// cell outside its own block, in both orientations, and has no separate transpose.
struct CouplingBlock {
  int cell_i = 0, cell_j = 0;  // layout indices
  std::vector<int> row_ptr;    // per vertex of I, size n_I + 1
  std::vector<int> cols;       // vertices of J
  int num_entries() const { return static_cast<int>(cols.size()); }
  bool is_self() const { return cell_i == cell_j; }
  // Entry index of the block (a, b), or -1 when it is not in the pattern.
  int find(int a, int b) const;
  bool operator==(const CouplingBlock&) const = default;
};

// The coupling block of cells I and J for the element pairs (e of I, f of J) that interact:
// every control of e couples with every control of f.
CouplingBlock coupling_of_element_pairs(int cell_i, const CellPattern& I, int cell_j, const CellPattern& J,
                                        const BasisTable& table_j, const std::vector<std::pair<int, int>>& element_pairs);

// The self-coupling block of cell c for its self-contacts (e < f): every control of e with
// every control of f, both orientations, except the vertex pairs the cell's own block holds
// already (controls shared by, or near to, both elements: their values go to the own block).
CouplingBlock self_coupling_of_element_pairs(int cell, const CellPattern& pattern, const BasisTable& table,
                                             const std::vector<std::pair<int, int>>& element_pairs);

// Values of every block of the Jacobian: the sink the cell and pair operators write into.
// cells[c] in the order of cell c's CellPattern; couplings[p] 9 per entry, row-major (k, l).
struct BlockValues {
  std::vector<std::vector<double>> cells;
  std::vector<std::vector<double>> couplings;
};

// The whole Jacobian's structure: every cell's own block (shared CellPatterns), the coupling
// blocks, and the global CSR pattern they make together with the global position of every
// block entry, so a global matrix is written (never searched) from the blocks, and a cell's
// block is read back from a global matrix (the block preconditioner).
class BlockPattern {
 public:
  BlockPattern(const Layout& layout, std::vector<std::shared_ptr<const CellPattern>> cells,
               std::vector<CouplingBlock> couplings);

  const Layout& layout() const { return layout_; }
  const SparsePattern& global() const { return global_; }
  int num_cells() const { return static_cast<int>(cells_.size()); }
  const CellPattern& cell(int c) const { return *cells_[c]; }
  const std::vector<CouplingBlock>& couplings() const { return couplings_; }

  // Zero-filled values of the right sizes for every block.
  BlockValues make_values() const;
  // Writes every block into the global CSR values (every global entry belongs to exactly one
  // block entry, so nothing needs zeroing first).
  void scatter(const BlockValues& blocks, double* global_values) const;
  // Cell c's own block (CellPattern order) read from global CSR values.
  void gather_cell(const double* global_values, int c, double* local_values) const;

 private:
  Layout layout_;
  std::vector<std::shared_ptr<const CellPattern>> cells_;
  std::vector<CouplingBlock> couplings_;
  SparsePattern global_;
  std::vector<std::vector<sunindextype>> cell_positions_;  // per cell entry
  // Per coupling entry e and k: position of (o_I + 3a + k, o_J + 3b) (then l = 0, 1, 2 follow)
  // and of the transposed (o_J + 3b + k, o_I + 3a).
  std::vector<std::vector<sunindextype>> forward_, transposed_;
};

}  // namespace activesurf
