# Fig. 6 at the slower growth, tau / t_D = 0.05 (cycle_time 20 tau), otherwise as
# growth_random_planes_fine.yaml: the paper's division rule (random planes through the
# mother's centre), l~ = 0.04, D~ = 0.15, level 3, seeds 1-3, four rounds (16 cells).
#   activesurf-sweep yaml/sweeps/growth_random_planes_fine_slow.yaml --output growth_fine_slow
# With the faster cycle's file, the pair gives Fig. 6B/6C (docs/validation.md):
#   activesurf-plot series largest_centre_distance,reduced_volume DIR/*.h5 --every 10
scenario: ../aggregate_growth.yaml
set:
  cells.0.level: 3
  adhesion.width: 0.04
  adhesion.r_min: 0.12
  adhesion.depth: 31.25
  adhesion.quadrature_subdivisions: 0
  growth.division_plane: random
  growth.cycle_time: 20
  growth.max_cells: 16
  adhesion.self_repulsion: true
  remeshing.aspect_ratio: 2.6
  time.end: 80
  time.output_interval: 1
seeds: [1, 2, 3]
observables: [time, cells, largest_centre_distance, reduced_volume, mean_speed, steps]
