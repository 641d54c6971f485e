#pragma once
#include <mpi.h>

#include <map>

#include "events/cell_work.hpp"

namespace activesurf {

// The events' per-cell work in a distributed run: each cell's owner computes it, and one
// all-gather gives every rank every result (each rank keeps the whole population, the run
// loop being replicated). A cell no rank owned at the last distribution (a daughter born at
// this stop) is computed by rank id mod ranks.
class OwnersCompute : public CellWork {
 public:
  OwnersCompute(MPI_Comm comm, std::map<CellId, int> owners);
  bool computes(CellId id) const override;
  std::string share(std::map<CellId, std::vector<double>>& results, const std::string& failure) const override;

 private:
  MPI_Comm comm_;
  int rank_ = 0, ranks_ = 1;
  std::map<CellId, int> owners_;
};

}  // namespace activesurf
