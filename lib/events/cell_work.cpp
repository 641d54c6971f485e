#include "events/cell_work.hpp"

#include <exception>
#include <stdexcept>

namespace activesurf {

std::map<CellId, std::vector<double>> compute_each(const CellWork& work, const std::vector<CellId>& ids,
                                                   const std::function<std::vector<double>(CellId)>& compute) {
  std::map<CellId, std::vector<double>> results;
  std::exception_ptr own;
  std::string failure;
  try {
    for (const CellId id : ids)
      if (work.computes(id)) results[id] = compute(id);
  } catch (const std::exception& e) {
    own = std::current_exception();
    failure = *e.what() ? e.what() : "an event's work on a cell failed";
  }
  const std::string first = work.share(results, failure);
  if (own) std::rethrow_exception(own);  // as it was thrown (a SolverError stays one)
  if (!first.empty()) throw std::runtime_error(first);
  return results;
}

}  // namespace activesurf
