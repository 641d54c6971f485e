#include "events/cell_spec.hpp"

#include "events/counter_random.hpp"

namespace activesurf {

double GrowthSpec::cycle_time_of(std::uint64_t cell) const {
  const double u = 2 * counter_uniform(seed, cell, RandomStream::cycle_time) - 1;
  return cycle_time * (1 + spread * u);
}

void set_target_volume(PressureControl& p, double birth_volume, double birth_time, double cycle_time) {
  p.volume_rate = cycle_time > 0 ? birth_volume / cycle_time : 0.0;
  p.target_volume = birth_volume - p.volume_rate * birth_time;
}

std::vector<double> pattern_tension_at_points(const CellSpec& spec, const BasisTable& table,
                                              const Eigen::Matrix3Xd& material) {
  // The pattern lives on the unit sphere of material coordinates (centre 0, radius 1).
  return sample_tension(spec.parameters, table, material, Eigen::Vector3d::Zero(), 1.0);
}

}  // namespace activesurf
