#include "events/material_points.hpp"

#include <limits>

namespace activesurf {

Eigen::Matrix3Xd nearest_material(const Tessellation& surface, const Tessellation& material,
                                  const Eigen::Matrix3Xd& points) {
  Eigen::Matrix3Xd out(3, points.cols());
  for (Eigen::Index j = 0; j < points.cols(); ++j) {
    double best = std::numeric_limits<double>::infinity();
    std::size_t nearest = 0;
    for (std::size_t i = 0; i < surface.vertices.size(); ++i) {
      const double d = (surface.vertices[i] - points.col(j)).squaredNorm();
      if (d < best) best = d, nearest = i;
    }
    out.col(j) = material.vertices[nearest].normalized();
  }
  return out;
}

}  // namespace activesurf
