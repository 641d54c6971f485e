# Fig. 4F: convergence of the doublet's pressure with the mesh size h at the paper's
# l~ = 0.02, kappa~ = 1e-2, for several D~ (the paper: a box plot over D~ per h, errors ~ h^3
# against a run at h ~ 0.02 l).
#   activesurf-sweep yaml/sweeps/doublet_convergence.yaml --output doublet_convergence --jobs 2
#   /usr/bin/python3 postproc/doublet_study.py convergence --from-sweep doublet_convergence
# Levels 2-5 (mean control edge h ~ 0.30, 0.15, 0.075, 0.038 l); level 5 is the reference,
# and the order is also fitted without one (P(h) = P* + C h^p over all four levels), since
# the paper's h ~ 0.02 l would be level 6 (40,962 control points a cell).
# l = 0.02, r_min = 3 l; D = D~ / (r_min l) = D~ / 0.0012; the cells start r_min + l apart.
# One subdivision of the interaction quadrature at every level: the quadrature refines with
# the mesh, so its error is part of the error in h. Tight tolerances and a strict rest
# criterion so that the time integration and the remaining motion are far below the
# finest level's error.
scenario: ../doublet.yaml
set:
  adhesion.width: 0.02
  adhesion.r_min: 0.06
  adhesion.skin: 0.02
  adhesion.quadrature_subdivisions: 1
  cells.0.center: [-1.04, 0, 0]
  cells.1.center: [1.04, 0, 0]
  integrator.relative_tolerance: 1.0e-6
  integrator.absolute_tolerance: 1.0e-8
  time.end: 40
  time.equilibrium_speed: 1.0e-5
vary:
  adhesion.depth: [41.666667, 66.666667, 83.333333, 100.0]   # D~ = 0.05, 0.08, 0.10, 0.12
points:
  - {name: L2, cells.0.level: 2, cells.1.level: 2}
  - {name: L3, cells.0.level: 3, cells.1.level: 3}
  - {name: L4, cells.0.level: 4, cells.1.level: 4}
  - {name: L5, cells.0.level: 5, cells.1.level: 5}
observables: [time, pressure, edge_length, pressure_rate, contact_fraction, mean_speed, steps]
