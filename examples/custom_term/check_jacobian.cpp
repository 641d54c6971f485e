// check-external-pressure: the exact Jacobian of a system with the external-pressure term
// against central finite differences of its residual, on a deformed cell (a term whose
// Jacobian is wrong fails here before it slows or misleads a run). Also checks that the term
// adds p dV/dX to the position rows, i.e. that it is the energy p V. Exit 0 when both hold.
#include <cmath>
#include <cstdio>

#include "assembly/cell_factory.hpp"
#include "assembly/mechanics_system.hpp"
#include "external_pressure.hpp"

using namespace activesurf;

namespace {

// The cell with the term added (p != 0) or as it is.
MechanicsSystem system_with(double p, const CellModel& base) {
  CellModel model = base;
  if (p != 0) model.extra_terms.push_back(std::make_shared<const ExternalPressure>(p));
  return MechanicsSystem({model});
}

}  // namespace

int main() {
  const double p = 0.7;
  CellParameters params;
  params.viscosity = 1.0;
  params.friction = 0.5;
  SphereCell cell = make_sphere_cell(1, 1.0, Eigen::Vector3d(0.1, -0.2, 0.3), params);
  // A deformed state: every control point moved by a smooth, non-symmetric field.
  for (int a = 0; a < cell.positions.cols(); ++a) {
    const Eigen::Vector3d x = cell.positions.col(a);
    cell.positions.col(a) += 0.1 * Eigen::Vector3d(std::sin(2 * x.y()), std::cos(3 * x.z()), x.x() * x.y());
  }
  const MechanicsSystem with = system_with(p, cell.model);
  const MechanicsSystem without = system_with(0, cell.model);
  const int n = with.size();
  std::vector<double> y(cell.positions.data(), cell.positions.data() + cell.positions.size());
  y.push_back(1.3);  // the cell's pressure
  std::vector<double> yp(n);
  for (int i = 0; i < n; ++i) yp[i] = 0.2 * std::sin(0.7 * i);
  const double t = 0.1, cj = 2.5;

  // Jacobian dF/dy + cj dF/dydot against central differences, column by column.
  const SparsePattern& pattern = with.pattern();
  std::vector<double> values(pattern.nnz());
  with.matrix(t, y.data(), yp.data(), 1.0, cj, values.data());
  double worst = 0, scale = 0;
  std::vector<double> Fp(n), Fm(n), Gp(n), Gm(n);
  const double h = 1e-6;
  for (int j = 0; j < n; ++j) {
    std::vector<double> yj = y, ypj = yp;
    yj[j] += h;
    with.residual(t, yj.data(), yp.data(), Fp.data());
    yj[j] -= 2 * h;
    with.residual(t, yj.data(), yp.data(), Fm.data());
    ypj[j] += h;
    with.residual(t, y.data(), ypj.data(), Gp.data());
    ypj[j] -= 2 * h;
    with.residual(t, y.data(), ypj.data(), Gm.data());
    for (int i = 0; i < n; ++i) {
      const double fd = (Fp[i] - Fm[i]) / (2 * h) + cj * (Gp[i] - Gm[i]) / (2 * h);
      const auto k = pattern.find(i, j);
      const double exact = k >= 0 ? values[k] : 0.0;
      worst = std::max(worst, std::abs(exact - fd));
      scale = std::max(scale, std::abs(fd));
    }
  }
  const bool jacobian_ok = worst < 1e-6 * scale;
  std::printf("Jacobian: largest difference to finite differences %.3g (largest entry %.3g): %s\n", worst, scale,
              jacobian_ok ? "ok" : "WRONG");

  // The term's residual is p dV/dX: the same as a cell pressure lower by p.
  std::vector<double> F_with(n), F_shifted(n);
  with.residual(t, y.data(), yp.data(), F_with.data());
  std::vector<double> y_shifted = y;
  y_shifted.back() -= p;
  without.residual(t, y_shifted.data(), yp.data(), F_shifted.data());
  double diff = 0, size = 0;
  for (int i = 0; i < n - 1; ++i) {
    diff = std::max(diff, std::abs(F_with[i] - F_shifted[i]));
    size = std::max(size, std::abs(F_with[i]));
  }
  const bool energy_ok = diff < 1e-12 * size;
  std::printf("position rows with the term = without it at pressure P - p: difference %.3g of %.3g: %s\n", diff, size,
              energy_ok ? "ok" : "WRONG");
  return jacobian_ok && energy_ok ? 0 : 1;
}
