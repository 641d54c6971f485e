# A cell whose active tension is higher at one pole (gamma = gamma_bar (1 + 0.5 cos theta))
# drives a cortical flow towards that pole; the mesh is carried with the material and
# distorts, so it is reparametrised whenever the worst control triangle's I_e exceeds 9
# (6 is equilateral). Units: l, gamma_bar, tau = eta / gamma_bar.
time:
  end: 4.0
  output_interval: 0.25
integrator:
  method: ida
  relative_tolerance: 1.0e-5
  absolute_tolerance: 1.0e-7
reparametrisation:
  quality_threshold: 9.0      # max I_e that triggers a reparametrisation (IDA root finding)
  period: 0.0                 # or every this much time (tau); 0: off
  mu: 1.0                     # weight of I_e in the mesh energy
  lambda: 1.0                 # weight of (J_e - 1)^2
  tolerance: 1.0e-2           # stop when the mesh velocity fell to this fraction
  max_iterations: 100
  max_move: 0.05              # per pseudo-step, in mean edge lengths
cells:
  - center: [0.0, 0.0, 0.0]
    radius: 1.0
    level: 2
    tension: 1.0              # used where no pattern is given
    # gamma(x) = sum value * Y_A^a(material direction), harmonics orthonormal on the unit
    # sphere without Condon-Shortley phase: Y_0^0 = 1/(2 sqrt(pi)), Y_1^0 = sqrt(3/(4 pi)) cos(theta)
    tension_pattern:
      - {A: 0, a: 0, value: 3.5449077018110318}   # 2 sqrt(pi): gamma_bar
      - {A: 1, a: 0, value: 1.0233267079464885}   # 0.5 / sqrt(3/(4 pi)): 0.5 gamma_bar cos(theta)
    bending_modulus: 0.01
    viscosity: 1.0
    friction: 0.5
    pressure: constrained
output: patterned_flow.h5
