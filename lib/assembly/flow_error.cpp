#include "assembly/flow_error.hpp"

#include <cmath>

#include "geometry/surface_integrals.hpp"
#include "subdivision/box_spline.hpp"

namespace activesurf {

double relative_l2_velocity_error(const BasisTable& table, const Positions& X, const Positions& Xdot,
                                  const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& reference) {
  double err2 = 0, ref2 = 0;
  for_each_surface_point(table, X, [&](int e, int q, const SurfacePoint& p, double dS) {
    const auto shape = table.shape_matrix(e, q);
    const auto controls = table.controls(e);
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (std::size_t a = 0; a < controls.size(); ++a) v += shape(kValue, static_cast<Eigen::Index>(a)) * Xdot.col(controls[a]);
    const Eigen::Vector3d vr = reference(p.x);
    err2 += (v - vr).squaredNorm() * dS;
    ref2 += vr.squaredNorm() * dS;
  });
  return std::sqrt(err2 / ref2);
}

}  // namespace activesurf
