# A growing aggregate (paper Sec. 3.4, Fig. 6): one cell grows and divides synchronously,
# four rounds to 16 cells. Each cell's target volume doubles over its cycle time t_D; at
# the end of it the cell divides through its centroid across its longest axis (Hertwig's
# rule; the first, round cell on a plane drawn from the seed), the daughters starting
# d* = r_min - l ln 2 apart (docs/user-guide.md, Growth and division).
#
# Nondimensional parameters (paper notation; ell = the founder's radius = 1, gamma_bar = 1,
# eta = 1, so times are in tau = eta / gamma_bar):
#   D~ = D r_min l / gamma_bar = 0.15  -> D = 0.15 / (0.3 * 0.1) = 5
#   l~ = 0.1, r_min~ = 3 l~: the smallest width a level-2 mesh resolves (its interaction
#   points lie ~l apart); the paper's l~ = 0.04 needs level 3, several times slower.
#   kappa~ = 1e-2, xi~ = 1e-3.
#   tau / t_D = 0.5 here (cycle_time 2); an order of magnitude slower growth, tau / t_D = 0.05:
#     --set growth.cycle_time=20 --set time.end=80 --set time.output_interval=2.5
#
# Why not the paper's uniformly random planes (division_plane: random): in the second round
# a cell cut within ~50 degrees of her contact face leaves a thin wedge daughter, which
# collapses through itself within 0.5 tau (the paper's model has no self-repulsion); the
# intersection guard then stops the run at t = 4.5 (seeds 1, 2, 3). With the optional
# adhesion.self_repulsion and remeshing seeds 1 and 2 pass that round, seed 3 still folds;
# at the paper's l~ = 0.04 (level 3, sweeps/growth_random_planes_fine.yaml) seeds 2 and 3
# pass that round and reach 16 cells (docs/performance.md).
time:
  end: 8.0                  # 4 cycles: the run ends as the fourth round is born (16 cells);
                            # later, a plate-like daughter folds (docs/performance.md)
  output_interval: 0.5
  equilibrium_speed: 0      # growing cells are never at rest
integrator:
  method: ida
  relative_tolerance: 1.0e-4
  absolute_tolerance: 1.0e-6
adhesion:
  depth: 5.0                # D
  width: 0.1                # l
  r_min: 0.3                # r_min = 3 l
  skin: 0.1
  quadrature_points: 12
growth:
  cycle_time: 2.0           # t_D [tau]
  division_plane: longest_axis
  seed: 1
  max_cells: 16
cells:
  - center: [0.0, 0.0, 0.0]
    radius: 1.0
    level: 2
    tension: 1.0
    bending_modulus: 0.01
    viscosity: 1.0
    friction: 0.001
output: aggregate_growth.h5
