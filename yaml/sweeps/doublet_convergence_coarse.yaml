# Fig. 4F at the README doublet's l~ = 0.1 (the paper's 0.02 needs level 5-6 meshes: the
# study at 0.02 is doublet_convergence.yaml): the pressure at a common time against the mesh
# size h, levels 1-4 (mean control edge h ~ 0.62, 0.31, 0.15, 0.077 l), D~ = 0.1,
# kappa~ = 1e-2.
#   activesurf-sweep yaml/sweeps/doublet_convergence_coarse.yaml --output doublet_convergence_coarse --jobs 2
#   /usr/bin/python3 postproc/doublet_study.py convergence --from-sweep doublet_convergence_coarse
# Every run stops at t = 10 (no rest test: the late creep, docs/validation.md, would stop the
# levels at different times), so that the pressures compared are those of one semi-discrete
# trajectory at one time; tolerances 1e-6 (level 1 and 2 runs at 1e-6 and 1e-7 agree to 2e-5
# and 2e-8 of P, where levels 1 and 2 differ by 9e-4: check the finest pair likewise). Cost on the 2-core VM: level 1 26 s,
# level 2 137 s at tolerance 1e-7; level 3 did not reach t = 1 in 75 min at 1e-7 beside two
# other runs, hence 1e-6. One subdivision of the interaction quadrature at every level, as in the
# study at 0.02: the quadrature refines with the mesh.
scenario: ../doublet.yaml
set:
  adhesion.quadrature_subdivisions: 1
  integrator.relative_tolerance: 1.0e-6
  integrator.absolute_tolerance: 1.0e-8
  time.end: 10
  time.output_interval: 1
  time.equilibrium_speed: 0
points:
  - {name: L1, cells.0.level: 1, cells.1.level: 1}
  - {name: L2, cells.0.level: 2, cells.1.level: 2}
  - {name: L3, cells.0.level: 3, cells.1.level: 3}
  - {name: L4, cells.0.level: 4, cells.1.level: 4}
observables: [time, pressure, edge_length, pressure_rate, contact_fraction, mean_speed, steps]
