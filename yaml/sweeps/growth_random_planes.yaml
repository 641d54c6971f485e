# Fig. 6 with the paper's division rule (a randomly oriented plane through the mother's
# centre), seeds 1-3, for tau / t_D = 0.5 and 0.05, four rounds (16 cells).
#   activesurf-sweep yaml/sweeps/growth_random_planes.yaml --output growth_random_planes --jobs 2
# At l~ = 0.1 the round-2 wedge daughters fold through themselves without two things the
# paper does not have, self-repulsion and remeshing (docs/performance.md), so both are on; a
# run that still folds ends with exit 4 and its row says when. Level 2, l~ = 0.1 (the
# paper's 0.04 needs level 3: growth_random_planes_fine.yaml).
scenario: ../aggregate_growth.yaml
set:
  growth.division_plane: random
  growth.max_cells: 32
  adhesion.self_repulsion: true
  remeshing.aspect_ratio: 2.6
points:
  - {name: fast, growth.cycle_time: 2, time.end: 8, time.output_interval: 0.5}
  - {name: slow, growth.cycle_time: 20, time.end: 80, time.output_interval: 2.5}
seeds: [1, 2, 3]
observables: [time, cells, largest_centre_distance, reduced_volume, mean_speed, steps]
