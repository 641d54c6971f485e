#include "model/incremental_dissipation.hpp"

#include "geometry/surface_integrals.hpp"

namespace activesurf {

void IncrementalDissipation::set_previous_state(const BasisTable& table, const Positions& X_n, double dt) {
  dt_ = dt;
  points_per_element_ = table.num_points();
  points_.resize(static_cast<std::size_t>(table.num_elements()) * table.num_points());
  for_each_surface_point(table, X_n, [&](int e, int q, const SurfacePoint& sp, double) {
    Point& p = points_[static_cast<std::size_t>(e) * points_per_element_ + q];
    for (int k = 0; k < 3; ++k) p.x[k] = sp.x[k];
    p.g11 = sp.g(0, 0), p.g12 = sp.g(0, 1), p.g22 = sp.g(1, 1);
    p.i11 = sp.ginv(0, 0), p.i12 = sp.ginv(0, 1), p.i22 = sp.ginv(1, 1);
    p.J = sp.jacobian;
  });
}

void IncrementalDissipation::add_point(const PointVariables<double>& z, int e, int q, double w, PointSums& out) const {
  add_invariant_chain<TermRole::energy>(Viscous{this}, z, e, q, w, out);
  // Friction xi J_n |x - x_n|^2 / (2 dt): gradient xi J_n (x - x_n) / dt, Hessian xi J_n / dt I.
  const Point& p = point(e, q);
  const double c = w * xi_ * p.J / dt_;
  for (int k = 0; k < 3; ++k) {
    const int i = PointSums::index(k, 0);
    out.g[i] += c * (z.x()[k] - p.x[k]);
    if (out.hessian) out.H(i, i) += out.alpha * c;
  }
}

}  // namespace activesurf
