# Issue 19, item 4, for the sheet: the perturbed 6x6 sheet at D~ = 0.15 (sheet_adhesion.yaml's
# settings) folds an edge cell through herself at t = 11 with the paper's model. Is that the
# mesh or the physics? Rerun with remeshing (the icosphere refit when a control triangle's
# aspect ratio passes 2.6) and with remeshing plus self-repulsion (neither is in the paper).
#   activesurf-sweep yaml/sweeps/sheet_fold_remedies.yaml --output sheet_fold_remedies --jobs 2
# Level 2, l~ = 0.1, as sheet_adhesion.yaml. Slow: ~2 h to t = 5, then more than an hour a tau
# on this 2-core VM (two runs side by side), as the compacting sheet's nets reach 2.6 again
# within ~0.4 tau of a remesh and every remesh restarts the integrator (docs/validation.md).
scenario: ../sheet_6x6.yaml
set:
  adhesion.depth: 5.0
  time.equilibrium_speed: 0
  time.equilibrium_rate: 1.0e-4
  perturbation.amplitude: 1.0e-3
  perturbation.rotate: true
  perturbation.seed: 1
  remeshing.aspect_ratio: 2.6
points:
  - {name: remeshing, adhesion.self_repulsion: false}
  - {name: remeshing_and_self_repulsion, adhesion.self_repulsion: true}
observables: [time, reduced_volume, contact_fraction, sheet_ratio, sheet_polarity, mean_speed, steps]
