# Is the slow creep of an adhering pair at late times physical or numerical? The default
# doublet (l~ = 0.1, D~ = 0.1, kappa~ = 1e-2) run to t = 40 without a rest criterion, on two
# mesh levels and at two integrator tolerances: a numerical creep changes with them, a
# physical one does not. pressure_rate is dP/dt over the last output interval.
#   activesurf-sweep yaml/sweeps/doublet_creep.yaml --output doublet_creep --jobs 2
scenario: ../doublet.yaml
set:
  time.end: 40
  time.equilibrium_speed: 1.0e-9
points:
  - {name: L2_rtol1e-4, cells.0.level: 2, cells.1.level: 2, integrator.relative_tolerance: 1.0e-4, integrator.absolute_tolerance: 1.0e-6}
  - {name: L2_rtol1e-6, cells.0.level: 2, cells.1.level: 2, integrator.relative_tolerance: 1.0e-6, integrator.absolute_tolerance: 1.0e-8}
  - {name: L3_rtol1e-4, cells.0.level: 3, cells.1.level: 3, integrator.relative_tolerance: 1.0e-4, integrator.absolute_tolerance: 1.0e-6}
  - {name: L3_rtol1e-6, cells.0.level: 3, cells.1.level: 3, integrator.relative_tolerance: 1.0e-6, integrator.absolute_tolerance: 1.0e-8}
observables: [time, pressure, pressure_rate, contact_fraction, mean_speed, edge_length, steps]
