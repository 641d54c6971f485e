# Fig. 5 (B, E, G): the 6x6 sheet to rest for D~ = 0.025 ... 0.15, its symmetry broken by a
# seeded perturbation (each cell's mesh turned at random, radial noise 1e-3) so that the
# polarity <|P_z|> of the inner cells measures the sheet, not round-off.
#   activesurf-sweep yaml/sweeps/sheet_adhesion.yaml --output sheet_adhesion
# D = D~ / (r_min l) = D~ / 0.03 (l~ = 0.1, level 2: the finest affordable serially; the
# paper's l~ = 0.04 needs level 3, issue 20's scalable solver). 22-80 min per run serially on
# 2 cores. "To rest": the shape-speed test is never met (the surfaces creep, docs/
# validation.md, The late creep), so the runs stop once no cell's pressure, area or contact
# area changes by more than 1e-4 per tau (relative), or at t = 40.
scenario: ../sheet_6x6.yaml
set:
  time.equilibrium_speed: 0
  time.equilibrium_rate: 1.0e-4
  perturbation.amplitude: 1.0e-3
  perturbation.rotate: true
  perturbation.seed: 1
vary:
  adhesion.depth: [0.8333333, 1.6666667, 2.3333333, 3.3333333, 4.1666667, 5.0]   # D~ = 0.025, 0.05, 0.07, 0.1, 0.125, 0.15
observables: [time, reduced_volume, contact_fraction, sheet_ratio, sheet_polarity, mean_speed, steps]
