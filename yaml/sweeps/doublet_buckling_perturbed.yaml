# Fig. 4A with the doublet's mirror symmetry broken: doublet_buckling.yaml (kappa~ = 1e-2,
# l~ = 0.04, D~ 0.15-0.22) with each cell's mesh turned by its own random rotation and 1 %
# radial noise (perturbation, docs/yaml-reference.md). Unperturbed, the two cells start as
# exact mirror images (to 1e-15) and the buckling mode of the contact face, both faces bending
# the same way, must grow from what the discretisation breaks of that symmetry; perturbed, it
# has a seed of 1 % from the start. The paper does not say how its doublets were started.
#   activesurf-sweep yaml/sweeps/doublet_buckling_perturbed.yaml --output doublet_buckling_perturbed --jobs 2
# Same discretisation as doublet_cap_theory.yaml (level 3, one quadrature subdivision).
scenario: ../doublet.yaml
set:
  perturbation.amplitude: 0.01
  perturbation.rotate: true
  perturbation.seed: 1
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
