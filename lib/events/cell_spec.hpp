#pragma once
#include <Eigen/Dense>
#include <cstdint>
#include <optional>
#include <vector>

#include "assembly/cell_factory.hpp"

namespace activesurf {

// One cell of a scenario: a fitted sphere or ellipsoid with its own parameters. Every cell of
// a run descends from one of these (its founder) and has the founder's parameters.
struct CellSpec {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d semi_axes = Eigen::Vector3d::Ones();  // a sphere of radius r has (r, r, r)
  int level = 2;
  CellParameters parameters;
};

// Cell growth (paper Sec. 3.4): every volume-constrained cell's target volume grows linearly,
// V0_I(t) = V0_I(birth) (1 + (t - t_birth) / t_D,I), doubling over its cycle time t_D,I =
// cycle_time (1 + spread u_I), u_I uniform in [-1, 1) drawn per cell from `seed`
// (counter_random.hpp). cycle_time 0: no growth.
// With `divide`, a cell divides at the end of its cycle (CellCycles): the plane through its
// volume centroid has the normal `plane` when given (every division), or, with
// `longest_axis`, Hertwig's rule (hertwig_normal: across the long axis), else one drawn
// uniformly on the sphere per mother from `seed`; the daughters start `separation` apart
// (default: the potential's optimal separation d* = r_min - l ln 2). A run that would hold
// more than `max_cells` cells at t_end is refused before it starts.
struct GrowthSpec {
  double cycle_time = 0, spread = 0;
  std::uint64_t seed = 1;
  bool divide = true;
  std::optional<Eigen::Vector3d> plane;
  bool longest_axis = false;
  double separation = 0;
  long max_cells = 1024;
  double cycle_time_of(std::uint64_t cell) const;
  bool divides() const { return cycle_time > 0 && divide; }
};

// The growth law (paper Sec. 3.4), the one place it is written: a cell born at t_b with volume
// V_b has the target volume V0(t) = V_b (1 + (t - t_b) / t_D) while it grows (its cycle time
// t_D > 0), and V_b without growth (t_D = 0).
void set_target_volume(PressureControl& p, double birth_volume, double birth_time, double cycle_time);

// Tension at every quadrature point of a cell from its pattern and the material coordinates
// of its control points (points of the unit sphere the pattern lives on).
std::vector<double> pattern_tension_at_points(const CellSpec& spec, const BasisTable& table,
                                              const Eigen::Matrix3Xd& material);

}  // namespace activesurf
