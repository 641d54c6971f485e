# Fig. 6 with the paper's division rule (a randomly oriented plane through the mother's
# centre) at the paper's l~ = 0.04 (r_min = 3 l, D~ = 0.15: D = 0.15 / (0.12 * 0.04) = 31.25),
# level 3 (642 control vertices per cell), seeds 1-3, tau / t_D = 0.5, four rounds (16 cells).
#   activesurf-sweep yaml/sweeps/growth_random_planes_fine.yaml --output growth_fine --jobs 2
# Self-repulsion and remeshing on as in growth_random_planes.yaml (not in the paper; at this
# l~ seeds 2 and 3 reach 8 cells without them too, docs/performance.md). No
# subdivision of the interaction quadrature: at level 3 its points lie ~0.026 apart, closer
# than l, and a doublet's rest state at l~ = 0.04 is that of one subdivision to 2e-4
# (docs/user-guide.md, Adhesion: choosing the mesh) at 2.6x less time. Seeds 2 and 3 reached
# 16 cells in ~80 min each, two at once on this VM (docs/performance.md, The paper's random
# planes).
scenario: ../aggregate_growth.yaml
set:
  cells.0.level: 3
  adhesion.width: 0.04
  adhesion.r_min: 0.12
  adhesion.depth: 31.25
  adhesion.quadrature_subdivisions: 0
  growth.division_plane: random
  growth.max_cells: 16
  adhesion.self_repulsion: true
  remeshing.aspect_ratio: 2.6
  time.end: 8
  time.output_interval: 0.1
seeds: [1, 2, 3]
observables: [time, cells, largest_centre_distance, reduced_volume, mean_speed, steps]
