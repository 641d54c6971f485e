# Fig. 4H near the paper's threshold alpha ~ 0.69: the asymmetric doublet of
# doublet_asymmetry.yaml (D~ = 0.072, kappa~ = 1e-2, l~ = 0.04, level 3) between its
# alpha = 0.65 (settles partly engulfed) and 0.7 (cell 1 spreads round cell 0 and passes
# through herself at t = 33, exit 4), to t = 80 or until the observables are stationary
# (1e-4 per tau: an engulfment in progress changes them a hundred times faster).
#   activesurf-sweep yaml/sweeps/doublet_asymmetry_threshold.yaml --output doublet_asymmetry_threshold
# Engulfment shows as cell 0's contact fraction approaching 1 and the centre distance falling
# towards the difference of the radii.
scenario: ../asymmetric_doublet.yaml
set:
  adhesion.depth: 15.0
  adhesion.width: 0.04
  adhesion.r_min: 0.12
  adhesion.skin: 0.04
  adhesion.quadrature_subdivisions: 1
  cells.0.center: [-1.08, 0, 0]
  cells.1.center: [1.08, 0, 0]
  cells.0.level: 3
  cells.1.level: 3
  time.end: 80
  time.output_interval: 1.0
  time.equilibrium_speed: 0
  time.equilibrium_rate: 1.0e-4
points:
  - {name: alpha0.675, cells.0.tension: 1.675, cells.1.tension: 0.325}
  - {name: alpha0.69, cells.0.tension: 1.69, cells.1.tension: 0.31}
observables: [time, largest_centre_distance, 'contact_fraction:0', 'contact_fraction:1', 'pressure:0', 'pressure:1', mean_speed]
