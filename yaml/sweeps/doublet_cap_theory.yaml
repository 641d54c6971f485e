# Fig. 4C at the paper's l~ = 0.04: the doublet's contact fraction and pressure against D~,
# for kappa~ = 1e-2 and 1e-3 (the cap theory is the limit kappa~, l~ -> 0), to rest.
#   activesurf-sweep yaml/sweeps/doublet_cap_theory.yaml --output doublet_cap_theory --jobs 2
# l = 0.04, r_min = 3 l; D = D~ / (r_min l) = D~ / 0.0048; the cells start r_min + l apart
# (inside the cut-off r_min + 3 l, not touching). Level 3 (h ~ 0.15) with one subdivision of
# the interaction quadrature puts its points ~0.02 apart, closer than l (docs/user-guide.md).
# docs/validation.md (Doublet against the spherical-cap theory) has the table.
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
  adhesion.depth: [10.416667, 20.833333, 31.25]   # D~ = 0.05, 0.10, 0.15
points:
  - {name: kappa1e-2, cells.0.bending_modulus: 0.01, cells.1.bending_modulus: 0.01}
  - {name: kappa1e-3, cells.0.bending_modulus: 0.001, cells.1.bending_modulus: 0.001}
observables: [time, contact_fraction, pressure, reduced_volume, mean_speed, steps]
