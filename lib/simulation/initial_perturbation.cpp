#include "simulation/initial_perturbation.hpp"

#include <cmath>

#include "events/counter_random.hpp"
#include "geometry/surface_integrals.hpp"

namespace activesurf {

Eigen::Matrix3d initial_rotation(std::uint64_t seed, std::uint64_t cell) {
  // Shoemake's uniform random unit quaternion from three uniforms.
  const double u1 = counter_uniform(seed, cell, RandomStream::initial_rotation, 0);
  const double u2 = counter_uniform(seed, cell, RandomStream::initial_rotation, 1);
  const double u3 = counter_uniform(seed, cell, RandomStream::initial_rotation, 2);
  const double two_pi = 2 * 3.14159265358979323846;
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  const Eigen::Quaterniond q(b * std::cos(two_pi * u3), a * std::sin(two_pi * u2), a * std::cos(two_pi * u2),
                             b * std::sin(two_pi * u3));
  return q.toRotationMatrix();
}

void perturb_initial_cell(Eigen::Matrix3Xd& positions, Eigen::Matrix3Xd& material, const BasisTable& table,
                          const InitialPerturbation& p, std::uint64_t cell) {
  if (p.rotate) {
    const Eigen::Matrix3d r = initial_rotation(p.seed, cell);
    positions = r * positions;
    material = r * material;
  }
  if (p.amplitude <= 0) return;
  const double volume = measure_surface(table, positions).volume;
  for (Eigen::Index i = 0; i < positions.cols(); ++i) {
    const double u = 2 * counter_uniform(p.seed, cell, RandomStream::initial_noise, static_cast<std::uint64_t>(i)) - 1;
    positions.col(i) *= 1 + p.amplitude * u;
  }
  positions *= std::cbrt(volume / measure_surface(table, positions).volume);
}

}  // namespace activesurf
