#include "geometry/surface_point.hpp"

#include "subdivision/box_spline.hpp"

namespace activesurf {

SurfacePoint evaluate_surface_point(const ShapeView& shape, std::span<const int> controls,
                                    const Positions& X) {
  SurfacePoint p;
  p.x.setZero();
  p.e1.setZero();
  p.e2.setZero();
  p.e11.setZero();
  p.e12.setZero();
  p.e22.setZero();
  for (std::size_t a = 0; a < controls.size(); ++a) {
    const Eigen::Vector3d Xa = X.col(controls[a]);
    const auto col = shape.col(static_cast<Eigen::Index>(a));
    p.x += col[kValue] * Xa;
    p.e1 += col[kD1] * Xa;
    p.e2 += col[kD2] * Xa;
    p.e11 += col[kD11] * Xa;
    p.e12 += col[kD12] * Xa;
    p.e22 += col[kD22] * Xa;
  }
  const Eigen::Vector3d cross = p.e1.cross(p.e2);
  p.jacobian = cross.norm();
  p.n = cross / p.jacobian;
  p.g << p.e1.dot(p.e1), p.e1.dot(p.e2), p.e1.dot(p.e2), p.e2.dot(p.e2);
  p.ginv = p.g.inverse();
  p.C << -p.n.dot(p.e11), -p.n.dot(p.e12), -p.n.dot(p.e12), -p.n.dot(p.e22);
  p.H = (p.ginv.cwiseProduct(p.C)).sum();
  return p;
}

}  // namespace activesurf
