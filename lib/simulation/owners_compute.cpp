#include "simulation/owners_compute.hpp"

#include "parallel/all_gathered.hpp"

namespace activesurf {

OwnersCompute::OwnersCompute(MPI_Comm comm, std::map<CellId, int> owners) : comm_(comm), owners_(std::move(owners)) {
  check_mpi(MPI_Comm_rank(comm_, &rank_), "MPI_Comm_rank");
  check_mpi(MPI_Comm_size(comm_, &ranks_), "MPI_Comm_size");
}

bool OwnersCompute::computes(CellId id) const {
  const auto found = owners_.find(id);
  return (found != owners_.end() ? found->second : static_cast<int>(id % ranks_)) == rank_;
}

std::string OwnersCompute::share(std::map<CellId, std::vector<double>>& results, const std::string& failure) const {
  // Two messages: each rank's error (NUL-terminated, empty for none), then per result its id,
  // length and numbers.
  std::vector<char> error(failure.begin(), failure.end());
  error.push_back('\0');
  const std::vector<char> errors = all_gathered(comm_, error, MPI_CHAR, "MPI_Allgatherv (event errors)");
  for (std::size_t at = 0; at < errors.size(); at += std::char_traits<char>::length(&errors[at]) + 1)
    if (errors[at] != '\0') return std::string(&errors[at]);
  std::vector<double> mine;
  for (const auto& [id, numbers] : results) {
    mine.push_back(static_cast<double>(id));
    mine.push_back(static_cast<double>(numbers.size()));
    mine.insert(mine.end(), numbers.begin(), numbers.end());
  }
  const std::vector<double> all = all_gathered(comm_, mine, MPI_DOUBLE, "MPI_Allgatherv (event results)");
  for (std::size_t at = 0; at < all.size();) {
    const auto id = static_cast<CellId>(all[at]);
    const auto n = static_cast<std::size_t>(all[at + 1]);
    results[id].assign(all.begin() + at + 2, all.begin() + at + 2 + n);
    at += 2 + n;
  }
  return "";
}

}  // namespace activesurf
