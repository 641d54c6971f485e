# Issue 19, item 4, for the sheet, with the paper's own remedy: the perturbed 6x6 sheet at
# D~ = 0.15 (sheet_adhesion.yaml's settings), which folds an edge cell through herself at
# t = 11 without any mesh care, here with the control meshes relaxed along the surface every
# tau (reparametrisation, paper Sec. 2.3: "performed after a number of steps of the physical
# evolution"; the paper gives no period). Compare sheet_fold_remedies.yaml (remeshing, and
# remeshing with self-repulsion, neither in the paper).
#   activesurf-sweep yaml/sweeps/sheet_fold_reparametrisation.yaml --output sheet_fold_reparametrisation
# Level 2, l~ = 0.1, as sheet_adhesion.yaml.
scenario: ../sheet_6x6.yaml
set:
  adhesion.depth: 5.0
  time.equilibrium_speed: 0
  time.equilibrium_rate: 1.0e-4
  perturbation.amplitude: 1.0e-3
  perturbation.rotate: true
  perturbation.seed: 1
vary:
  reparametrisation.period: [1.0]
observables: [time, reduced_volume, contact_fraction, sheet_ratio, sheet_polarity, mean_speed, steps]
