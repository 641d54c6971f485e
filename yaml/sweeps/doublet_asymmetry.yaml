# Fig. 4H: the asymmetric doublet at the paper's D~ = 0.072, kappa~ = 1e-2, l~ = 0.04 for
# tension asymmetries alpha = (g1 - g2) / (g1 + g2) up to 0.7 (the paper: beyond ~0.69 the
# softer cell 1 self-intersects before engulfing cell 0; a run that does ends with exit 4).
#   activesurf-sweep yaml/sweeps/doublet_asymmetry.yaml --output doublet_asymmetry --jobs 2
# D = 0.072 / (r_min l) = 15; discretisation as in doublet_cap_theory.yaml.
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
  time.end: 40
  time.equilibrium_speed: 1.0e-4
points:
  - {name: alpha0.0, cells.0.tension: 1.0, cells.1.tension: 1.0}
  - {name: alpha0.2, cells.0.tension: 1.2, cells.1.tension: 0.8}
  - {name: alpha0.4, cells.0.tension: 1.4, cells.1.tension: 0.6}
  - {name: alpha0.5, cells.0.tension: 1.5, cells.1.tension: 0.5}
  - {name: alpha0.6, cells.0.tension: 1.6, cells.1.tension: 0.4}
  - {name: alpha0.65, cells.0.tension: 1.65, cells.1.tension: 0.35}
  - {name: alpha0.7, cells.0.tension: 1.7, cells.1.tension: 0.3}
observables: [time, largest_centre_distance, 'contact_fraction:0', 'contact_fraction:1', 'pressure:0', 'pressure:1', mean_speed]
