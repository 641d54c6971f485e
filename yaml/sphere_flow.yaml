# Single-cell flow validation (paper Sec. 3.1): a sphere of radius l with a tension pattern,
# imposed pressure P = 2 gamma_bar / l, xi l^2 / eta = 4, C0 l = 1, for kappa~ = kappa / (gamma_bar l^2)
# in {0, 0.1, 1}. Units: l = 1, gamma_bar = 1, eta = 1 (time unit tau = eta / gamma_bar).
radius: 1.0                  # l
viscosity: 1.0               # eta
friction: 4.0                # xi
spontaneous_curvature: 1.0   # C0
pressure: 2.0                # imposed P
bending_moduli: [0.0, 0.1, 1.0]   # kappa
levels: [2, 3, 4]            # icosphere levels (10*4^L + 2 control vertices)
quadrature_points: 6
output: sphere_flow.h5
# gamma(x) = sum value * Y_A^a(x/|x|) / l: real harmonics orthonormal on the unit sphere, no
# Condon-Shortley phase (docs/sphere-flow.md). Paper: gamma^00 = 2 sqrt(pi) gamma_bar l,
# gamma^Aa = gamma_bar l a^2 / A^2 for 2 <= A <= 4.
tension_pattern:
  - {A: 0, a: 0, value: 3.5449077018110318}
  - {A: 2, a: -2, value: 1}
  - {A: 2, a: -1, value: 0.25}
  - {A: 2, a: 1, value: 0.25}
  - {A: 2, a: 2, value: 1}
  - {A: 3, a: -3, value: 1}
  - {A: 3, a: -2, value: 0.4444444444444444}
  - {A: 3, a: -1, value: 0.1111111111111111}
  - {A: 3, a: 1, value: 0.1111111111111111}
  - {A: 3, a: 2, value: 0.4444444444444444}
  - {A: 3, a: 3, value: 1}
  - {A: 4, a: -4, value: 1}
  - {A: 4, a: -3, value: 0.5625}
  - {A: 4, a: -2, value: 0.25}
  - {A: 4, a: -1, value: 0.0625}
  - {A: 4, a: 1, value: 0.0625}
  - {A: 4, a: 2, value: 0.25}
  - {A: 4, a: 3, value: 0.5625}
  - {A: 4, a: 4, value: 1}
