# Fig. 5G: is the lean of the perturbed sheet at D~ = 0.1 and 0.125 (<P_z> 0.4-0.6 of
# <|P_z|>, sheet_adhesion.yaml, seed 1) the seed's or the sheet's? The same runs with other
# draws of the perturbation (each cell's mesh turned at random, radial noise 1e-3).
#   activesurf-sweep yaml/sweeps/sheet_adhesion_seeds.yaml --output sheet_adhesion_seeds
# Settings as sheet_adhesion.yaml (l~ = 0.1, level 2; rest: no cell's pressure, area or
# contact area changing by more than 1e-4 per tau, or t = 40); 30-80 min per run serially.
scenario: ../sheet_6x6.yaml
set:
  time.equilibrium_speed: 0
  time.equilibrium_rate: 1.0e-4
  perturbation.amplitude: 1.0e-3
  perturbation.rotate: true
vary:
  adhesion.depth: [3.3333333, 4.1666667]   # D~ = 0.1, 0.125
seeds: [2, 3]
seed_key: perturbation.seed
observables: [time, reduced_volume, contact_fraction, sheet_ratio, sheet_polarity, mean_speed, steps]
