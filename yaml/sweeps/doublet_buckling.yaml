# Fig. 4A: the buckling threshold of the doublet's contact face, the paper's
# D~ > 2 / beta ~ 0.187, at its kappa~ = 1e-2, l~ = 0.04: D~ from 0.15 to 0.22.
#   activesurf-sweep yaml/sweeps/doublet_buckling.yaml --output doublet_buckling --jobs 2
# A flat contact has contact_roughness ~ 0 (mesh scale); a buckled one the fold's size; the
# paper finds that buckling ends in self-intersection (exit 4, the row's time says when).
# Started exactly mirror-symmetric, as here, the face stays flat to 0.22 within 40 tau; with
# the symmetry broken it gives way at 0.22 (doublet_buckling_perturbed.yaml).
# Same discretisation as doublet_cap_theory.yaml (level 3, one quadrature subdivision).
scenario: ../doublet.yaml
set:
  adhesion.width: 0.04
  adhesion.r_min: 0.12
  adhesion.skin: 0.04
  adhesion.quadrature_subdivisions: 1
  cells.0.center: [-1.08, 0, 0]
  cells.1.center: [1.08, 0, 0]
  cells.0.level: 3
  cells.1.level: 3
  time.end: 40
  time.equilibrium_speed: 1.0e-4
vary:
  # D = D~ / 0.0048 for D~ = 0.15, 0.16, ..., 0.22
  adhesion.depth: [31.25, 33.333333, 35.416667, 37.5, 39.583333, 41.666667, 43.75, 45.833333]
observables: [time, contact_fraction, contact_roughness, pressure, reduced_volume, mean_speed]
