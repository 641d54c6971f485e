#pragma once
#include <vector>

#include "geometry/surface_point.hpp"

namespace activesurf {

// An element of cell I and an element of cell J (I < J) with at least one pair of
// quadrature points closer than the search radius.
struct ElementPair {
  int cell_i, element_i, cell_j, element_j;
  bool operator==(const ElementPair&) const = default;
  bool operator<(const ElementPair& o) const;
};

struct CellSurface {
  const BasisTable* table;  // the interaction quadrature
  Positions X;
};

// All element pairs of distinct cells within `radius` (= cut-off + skin). Cells are first
// paired by their bounding boxes (sort and sweep along x: O(N log N + pairs), no all-pairs
// loop over cells), then each candidate pair is searched with a k-d tree (nanoflann) over
// the elements of one cell (balls around their quadrature points), and each candidate
// element pair is decided exactly on its points. Returned sorted and unique.
std::vector<ElementPair> find_contact_pairs(const std::vector<CellSurface>& cells, double radius);

// The same by brute force over all point pairs: the reference for tests.
std::vector<ElementPair> find_contact_pairs_brute_force(const std::vector<CellSurface>& cells, double radius);

}  // namespace activesurf
