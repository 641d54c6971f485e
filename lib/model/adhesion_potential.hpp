#pragma once

namespace activesurf {

// The cell-cell interaction potential of paper Eqs. 25-27: a Morse potential of depth D,
// width l and minimum at r_min, multiplied by a C2 smooth step that takes it to exactly zero
// at r_cut = r_min + 3 l:
//   phi(r) = D [(1 - exp((r_min - r)/l))^2 - 1] w(r; r_min, r_min + 3l).
class AdhesionPotential {
 public:
  AdhesionPotential(double depth, double width, double r_min);
  // The repulsive part of this potential alone, D (1 - exp((r_min - r)/l))^2 for r < r_min and
  // zero beyond (the self-repulsion of a cell's own surface: C1 at r_min, where its curvature
  // jumps from 2 D / l^2 to zero).
  AdhesionPotential repulsive_part() const;

  double depth() const { return D_; }
  double width() const { return l_; }
  double r_min() const { return r_min_; }
  bool repulsive_only() const { return repulsive_only_; }
  double cutoff() const { return repulsive_only_ ? r_min_ : r_min_ + 3 * l_; }

  // phi and its first two derivatives at r > 0.
  struct Value {
    double phi, dphi, d2phi;
  };
  Value operator()(double r) const;
  // The same for n distances at once (all below the cut-off), written as array expressions
  // so the exponentials vectorise: the point-pair loops of the adhesion term spend most of
  // their time here. Whole chunks of `chunk` distances are vectorised, the rest done one by one.
  static constexpr int chunk = 8;
  void evaluate(const double* r, int n, double* phi, double* dphi, double* d2phi) const;

  // Effective contact tension (of the full potential) of two parallel flat surfaces at distance d (Eq. 37):
  // zeta(d) = int_0^inf r phi(sqrt(r^2 + d^2)) dr = int_d^r_cut rho phi(rho) d rho.
  double zeta(double d) const;
  // The d that minimises zeta (where phi(d) = 0: d = r_min - l ln 2) and
  // beta = -2 pi min zeta / (D r_min l), the constant of Eq. 38 (about 10.7 for r_min / l = 3;
  // two flat surfaces at distance d interact with 2 pi zeta(d) per unit area).
  double equilibrium_separation() const;
  double beta() const;

 private:
  double D_, l_, r_min_;
  bool repulsive_only_ = false;
};

}  // namespace activesurf
