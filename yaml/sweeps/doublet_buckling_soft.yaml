# Fig. 4A/4C: the buckling threshold with the smaller bending modulus kappa~ = 1e-3 (the paper:
# the threshold 2 / beta ~ 0.187 is "well predicted by the simulation with smallest l and
# kappa"; bending raises it: at kappa~ = 1e-2 the contact holds to D~ = 0.20,
# doublet_buckling.yaml and doublet_buckling_perturbed.yaml). Otherwise the same runs as
# doublet_buckling.yaml. Buckling shows as contact_roughness growing from the flat face's
# ~0.01 (docs/validation.md, The buckling threshold).
#   activesurf-sweep yaml/sweeps/doublet_buckling_soft.yaml --output doublet_buckling_soft --jobs 2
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
  cells.0.bending_modulus: 0.001
  cells.1.bending_modulus: 0.001
  time.end: 40
  time.equilibrium_speed: 1.0e-4
vary:
  # D = D~ / 0.0048 for D~ = 0.16, 0.17, 0.175, 0.18, ..., 0.22
  adhesion.depth: [33.333333, 35.416667, 36.458333, 37.5, 39.583333, 41.666667, 43.75, 45.833333]
observables: [time, contact_fraction, contact_roughness, pressure, reduced_volume, mean_speed]
