# The 6x6 epithelial sheet at the paper's resolution (paper Sec. 3.3, Fig. 5): l~ = 0.04,
# r_min~ = 3 l~, level-3 meshes (642 control vertices per cell, 36 x 1,927 = 69,372 unknowns);
# otherwise sheet_6x6.yaml: kappa~ = 1e-2, xi~ = 1e-3, D~ = 0.1, free boundary.
# The lattice is sheet_6x6.yaml's scaled to the side s = 2 ell + r_min + l = 2.16 (0.9 x 2.4).
#   D = D~ / (r_min l) = 0.1 / (0.12 x 0.04) = 20.833
# The interaction rule on 4 sub-triangles per element puts its points closer than l, as in
# the level-3 doublets (yaml/sweeps/doublet_cap_theory.yaml). Meant for distributed runs
# (docs/performance.md, Memory), e.g. with MUMPS's distributed LU in a build with PETSc (a
# third less memory than the default rank blocks; `cells` is leaner still but needs far more
# GMRES iterations):
#   mpirun -np 2 build/drivers/activesurf-run yaml/sheet_6x6_fine.yaml \
#       --set integrator.distributed_preconditioner=petsc
time:
  end: 40.0
  output_interval: 1.0
  equilibrium_speed: 0
  equilibrium_rate: 1.0e-4
integrator:
  method: ida
  relative_tolerance: 1.0e-4
  absolute_tolerance: 1.0e-6
adhesion:
  depth: 20.833333333333332   # D
  width: 0.04                 # l
  r_min: 0.12                 # r_min = 3 l
  skin: 0.04
  quadrature_subdivisions: 1
cells:
  - {center: [-5.940000, -4.676537, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-3.780000, -4.676537, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-1.620000, -4.676537, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [0.540000, -4.676537, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [2.700000, -4.676537, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [4.860000, -4.676537, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-4.860000, -2.805922, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-2.700000, -2.805922, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-0.540000, -2.805922, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [1.620000, -2.805922, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [3.780000, -2.805922, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [5.940000, -2.805922, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-5.940000, -0.935307, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-3.780000, -0.935307, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-1.620000, -0.935307, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [0.540000, -0.935307, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [2.700000, -0.935307, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [4.860000, -0.935307, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-4.860000, 0.935307, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-2.700000, 0.935307, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-0.540000, 0.935307, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [1.620000, 0.935307, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [3.780000, 0.935307, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [5.940000, 0.935307, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-5.940000, 2.805922, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-3.780000, 2.805922, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-1.620000, 2.805922, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [0.540000, 2.805922, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [2.700000, 2.805922, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [4.860000, 2.805922, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-4.860000, 4.676537, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-2.700000, 4.676537, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-0.540000, 4.676537, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [1.620000, 4.676537, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [3.780000, 4.676537, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [5.940000, 4.676537, 0.0], radius: 1.0, level: 3, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
output: sheet_6x6_fine.h5
