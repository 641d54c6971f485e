# Fig. 4E: the distance between the two cells of a doublet at D~ = 0.14 for several l~ and
# kappa~ (the paper: "l~ modulates the distance between the two cells"; kappa~ smooths the
# patch's edge). The patch separation d is the contact_gap observable; the flat patch's
# d, where 2 pi d phi(d) = P (activesurf.doublet_theory.patch_gap), is printed beside it by
#   activesurf-sweep yaml/sweeps/doublet_gap.yaml --output doublet_gap --jobs 2
#   /usr/bin/python3 postproc/doublet_study.py gap --sweep doublet_gap
# r_min = 3 l, D = D~ / (r_min l); the cells start r_min + l apart. Level 2 resolves
# l~ = 0.1; l~ = 0.04 and 0.02 use level 3 with one subdivision of the interaction
# quadrature (its points ~0.02 apart), as the Fig. 4C sweeps do.
scenario: ../doublet.yaml
set:
  time.end: 40
  time.equilibrium_speed: 1.0e-4
points:
  - {name: l0.1_kappa1e-2, adhesion.width: 0.1, adhesion.r_min: 0.3, adhesion.skin: 0.1, adhesion.depth: 4.6666667,
     adhesion.quadrature_subdivisions: 0, cells.0.level: 2, cells.1.level: 2,
     cells.0.center: [-1.2, 0, 0], cells.1.center: [1.2, 0, 0],
     cells.0.bending_modulus: 0.01, cells.1.bending_modulus: 0.01}
  - {name: l0.1_kappa1e-3, adhesion.width: 0.1, adhesion.r_min: 0.3, adhesion.skin: 0.1, adhesion.depth: 4.6666667,
     adhesion.quadrature_subdivisions: 0, cells.0.level: 2, cells.1.level: 2,
     cells.0.center: [-1.2, 0, 0], cells.1.center: [1.2, 0, 0],
     cells.0.bending_modulus: 0.001, cells.1.bending_modulus: 0.001}
  - {name: l0.04_kappa1e-2, adhesion.width: 0.04, adhesion.r_min: 0.12, adhesion.skin: 0.04, adhesion.depth: 29.166667,
     adhesion.quadrature_subdivisions: 1, cells.0.level: 3, cells.1.level: 3,
     cells.0.center: [-1.08, 0, 0], cells.1.center: [1.08, 0, 0],
     cells.0.bending_modulus: 0.01, cells.1.bending_modulus: 0.01}
  - {name: l0.04_kappa1e-3, adhesion.width: 0.04, adhesion.r_min: 0.12, adhesion.skin: 0.04, adhesion.depth: 29.166667,
     adhesion.quadrature_subdivisions: 1, cells.0.level: 3, cells.1.level: 3,
     cells.0.center: [-1.08, 0, 0], cells.1.center: [1.08, 0, 0],
     cells.0.bending_modulus: 0.001, cells.1.bending_modulus: 0.001}
  - {name: l0.02_kappa1e-2, adhesion.width: 0.02, adhesion.r_min: 0.06, adhesion.skin: 0.02, adhesion.depth: 116.66667,
     adhesion.quadrature_subdivisions: 1, cells.0.level: 3, cells.1.level: 3,
     cells.0.center: [-1.04, 0, 0], cells.1.center: [1.04, 0, 0],
     cells.0.bending_modulus: 0.01, cells.1.bending_modulus: 0.01}
  - {name: l0.02_kappa1e-3, adhesion.width: 0.02, adhesion.r_min: 0.06, adhesion.skin: 0.02, adhesion.depth: 116.66667,
     adhesion.quadrature_subdivisions: 1, cells.0.level: 3, cells.1.level: 3,
     cells.0.center: [-1.04, 0, 0], cells.1.center: [1.04, 0, 0],
     cells.0.bending_modulus: 0.001, cells.1.bending_modulus: 0.001}
observables: [time, contact_gap, largest_centre_distance, contact_fraction, pressure, contact_roughness, mean_speed]
