# An ellipsoidal cell relaxing to a sphere in a medium at pressure 0.5 (the term of this
# example). Its shape follows the same flow as without the medium; its pressure is higher by 0.5.
time: {end: 1.0, output_interval: 0.25}
integrator: {method: ida}
terms:
  - {type: external_pressure, pressure: 0.5}
cells:
  - {semi_axes: [1.2, 1.0, 0.85], level: 2, tension: 1.0, viscosity: 1.0, friction: 1.0}
output: cell_in_medium.h5
