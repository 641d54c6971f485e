// Adhesion cost: one doublet of fitted spheres at the optimal gap d*, per mesh level: the
// contact search, the adhesion part of a residual and of a Jacobian, and the full residual
// and Jacobian (clusters of many cells: bench_linear_solvers).
// Usage: bench_adhesion [max_level]
#include <cstdio>
#include <cstdlib>

#include "bench_cluster.hpp"
#include "bench_timing.hpp"

using namespace activesurf;
using bench::Clock;
using bench::seconds_since;
using bench::time_per_call;
using bench::Cluster;
using bench::make_cluster;

namespace {

// Seconds for the first contact build, which includes the sparsity pattern, and for a
// forced rebuild that finds the same pairs and only searches.
std::pair<double, double> time_contacts(MechanicsSystem& s, const std::vector<double>& y) {
  const auto t0 = Clock::now();
  s.update_contacts(y.data(), true);
  const double pattern = seconds_since(t0);
  return {pattern, time_per_call([&] { s.update_contacts(y.data(), true); }, 0.5)};
}

}  // namespace

int main(int argc, char** argv) {
  const int max_level = argc > 1 ? std::atoi(argv[1]) : 4;
  std::printf("doublet at d*, D~ = 0.1, r_min = 3 l, 12-point interaction rule\n");
  std::printf("%5s %6s %4s %8s %9s %12s %10s %11s %11s %11s %11s\n", "level", "l", "sub", "dofs", "el.pairs",
              "+pattern[s]", "search[s]", "adh.res[s]", "adh.jac[s]", "residual[s]", "jacobian[s]");
  struct Case {
    int level;
    double width;
    int subdivisions;
  };
  std::vector<Case> cases;
  for (int level = 2; level <= max_level; ++level) cases.push_back({level, 0.1, 0});
  cases.push_back({3, 0.02, 1});
  for (const auto& k : cases) {
    Cluster c = make_cluster({Eigen::Vector3d(-0.5, 0, 0), Eigen::Vector3d(0.5, 0, 0)}, k.level, k.width, k.subdivisions);
    MechanicsSystem& s = *c.system;
    const auto [t_pattern, t_search] = time_contacts(s, c.y);
    std::vector<double> F(s.size()), values(s.pattern().nnz());
    const double t_adh_res = time_per_call([&] { s.add_adhesion(c.y.data(), F.data(), 0, nullptr); });
    BlockValues blocks = s.block_pattern()->make_values();
    const double t_adh_jac = time_per_call([&] { s.add_adhesion(c.y.data(), nullptr, 1.0, &blocks); });
    const double t_res = time_per_call([&] { s.residual(0, c.y.data(), c.yp.data(), F.data()); });
    const double t_jac = time_per_call([&] { s.matrix(0, c.y.data(), c.yp.data(), 1.0, 10.0, values.data()); });
    std::printf("%5d %6.2f %4d %8d %9zu %12.4f %10.4f %11.4f %11.4f %11.4f %11.4f\n", k.level, k.width, k.subdivisions,
                s.size(), s.contacts().size(), t_pattern, t_search, t_adh_res, t_adh_jac, t_res, t_jac);
  }

  return 0;
}
