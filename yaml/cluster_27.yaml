# A 3 x 3 x 3 cluster of 27 identical cells (issue 20's cluster, docs/performance.md): centres
# on a cubic lattice of side 2.4 (gap 0.4, inside the potential's cut-off r_min + 3 l = 0.6,
# not touching), the doublet's parameters otherwise (D~ = 0.1, l~ = 0.1, kappa~ = 1e-2,
# xi~ = 1e-3, level 2: 27 x 487 = 13,149 unknowns). The cells snap into 54 contacts; the
# centre cell has six neighbours. For the linear solvers' iteration counts under mpirun, e.g.
#   mpirun -np 2 build/drivers/activesurf-run yaml/cluster_27.yaml --set time.end=0.05
time:
  end: 10.0
  output_interval: 0.5
  equilibrium_speed: 3.0e-4
integrator:
  method: ida
  relative_tolerance: 1.0e-4
  absolute_tolerance: 1.0e-6
adhesion:
  depth: 3.3333333333333335   # D
  width: 0.1                  # l
  r_min: 0.3                  # r_min = 3 l
  skin: 0.1
  quadrature_points: 12
cells:
  - {center: [-2.4, -2.4, -2.4], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-2.4, -2.4, 0.0], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-2.4, -2.4, 2.4], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-2.4, 0.0, -2.4], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-2.4, 0.0, 0.0], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-2.4, 0.0, 2.4], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-2.4, 2.4, -2.4], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-2.4, 2.4, 0.0], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [-2.4, 2.4, 2.4], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [0.0, -2.4, -2.4], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [0.0, -2.4, 0.0], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [0.0, -2.4, 2.4], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [0.0, 0.0, -2.4], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [0.0, 0.0, 0.0], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [0.0, 0.0, 2.4], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [0.0, 2.4, -2.4], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [0.0, 2.4, 0.0], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [0.0, 2.4, 2.4], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [2.4, -2.4, -2.4], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [2.4, -2.4, 0.0], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [2.4, -2.4, 2.4], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [2.4, 0.0, -2.4], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [2.4, 0.0, 0.0], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [2.4, 0.0, 2.4], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [2.4, 2.4, -2.4], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [2.4, 2.4, 0.0], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
  - {center: [2.4, 2.4, 2.4], radius: 1.0, level: 2, tension: 1.0, bending_modulus: 0.01, viscosity: 1.0, friction: 0.001}
output: cluster_27.h5
