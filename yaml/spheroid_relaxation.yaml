# A prolate spheroid (aspect ratio 1.4, volume of the unit sphere) relaxing to a sphere under
# uniform tension with its volume constrained. Units: lengths l, tension gamma_bar, time
# tau = eta / gamma_bar. Expect P -> 2 gamma / R = 2 and a sphere of radius 1.
time:
  end: 10.0                  # tau
  output_interval: 0.5       # tau
  equilibrium_speed: 1.0e-5  # stop when the shape moves slower (l / tau, normal, rigid motion removed); 0: off
integrator:
  method: ida                # ida (adaptive BDF) or euler (fixed dt, reference)
  relative_tolerance: 1.0e-6
  absolute_tolerance: 1.0e-8
  max_order: 5
  dt: 0.01                   # euler only
quadrature_points: 6
cells:
  - center: [0.0, 0.0, 0.0]
    semi_axes: [1.4, 0.8451542547, 0.8451542547]   # a * b * c = 1
    level: 2
    tension: 1.0
    bending_modulus: 0.0
    viscosity: 1.0
    friction: 0.1
    pressure: constrained
    volume_relaxation_time: 0.05
output: spheroid_relaxation.h5
