# Fig. 5 at the paper's l~ = 0.04 (sheet_6x6_fine.yaml: level 3, 69,372 unknowns), otherwise
# as sheet_adhesion.yaml: the seeded perturbation (meshes turned at random, radial noise 1e-3)
# and the rest criterion (no cell's pressure, area or contact area changing by more than 1e-4
# per tau, relative, or t = 40). Each run on 2 MPI ranks:
#   activesurf-sweep yaml/sweeps/sheet_adhesion_fine.yaml --output sheet_adhesion_fine
# D = D~ / (r_min l) = D~ / 0.0048; D~ = 0.1 first (the fine sheet's own value), then
# 0.025, 0.05, 0.07, 0.125, 0.15.
# The interaction quadrature without its subdivision: at level 3 its points lie ~0.026 apart,
# inside the width l = 0.04, and a residual costs a third (docs/performance.md, The sheet at
# the paper's l~ = 0.04; the doublet's rest state changes by 2e-4, docs/user-guide.md).
# Slow: the first run reached t = 0.136 in 99 min on a 2-core VM, 13.3 GB (docs/performance.md,
# The sheet at the paper's l~ = 0.04); in a build with PETSc, `integrator.distributed_preconditioner:
# petsc` (MUMPS) added to `set:` holds a third less (7.6 GB at t = 0.05).
scenario: ../sheet_6x6_fine.yaml
ranks: 2
set:
  adhesion.quadrature_subdivisions: 0
  time.output_interval: 0.5
  perturbation.amplitude: 1.0e-3
  perturbation.rotate: true
  perturbation.seed: 1
vary:
  adhesion.depth: [20.8333333, 5.2083333, 10.4166667, 14.5833333, 26.0416667, 31.25]
observables: [time, reduced_volume, contact_fraction, sheet_ratio, sheet_polarity, mean_speed, steps]
