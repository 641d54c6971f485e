#pragma once
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "assembly/layout.hpp"

namespace activesurf {

// Who computes an event's per-cell work (a reparametrisation, a remesh, a division's
// daughters). In a serial run this process computes every cell's; in a distributed one each
// cell's owner computes hers and the results are shared (simulation/owners_compute.hpp), so
// that an event's cost on a rank follows her own cells rather than all of them.
class CellWork {
 public:
  virtual ~CellWork() = default;
  // Does this process compute cell `id`'s work?
  virtual bool computes(CellId /*id*/) const { return true; }
  // `results`: on entry the results this process computed (each a cell's numbers), on return
  // every process's. `failure`: this process's error ("" for none); returned: the first
  // process's error, so that every process stops alike.
  virtual std::string share(std::map<CellId, std::vector<double>>& /*results*/, const std::string& failure) const {
    return failure;
  }
};

// compute(id) for the ids in `ids` that this process computes, then shared: every id's result
// on every process. An exception in any process's compute is thrown on every process (a
// std::runtime_error with its message; the failing process rethrows its own), so that none
// waits for one that failed.
std::map<CellId, std::vector<double>> compute_each(const CellWork& work, const std::vector<CellId>& ids,
                                                   const std::function<std::vector<double>(CellId)>& compute);

}  // namespace activesurf
