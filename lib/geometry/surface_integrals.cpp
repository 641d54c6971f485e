#include "geometry/surface_integrals.hpp"

namespace activesurf {

SurfaceMeasures measure_surface(const BasisTable& table, const Positions& X) {
  SurfaceMeasures m;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  for_each_surface_point(table, X, [&](int, int, const SurfacePoint& p, double dS) {
    m.area += dS;
    m.volume += p.x.dot(p.n) * dS / 3.0;
    first_moment += p.x * dS;
  });
  m.centroid = first_moment / m.area;
  return m;
}

}  // namespace activesurf
