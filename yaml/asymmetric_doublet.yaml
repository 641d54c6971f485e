# An asymmetric doublet (paper Fig. 4G-I): two adhering cells with different active tensions
# gamma^1, gamma^2, alpha = (gamma^1 - gamma^2) / (gamma^1 + gamma^2). The softer cell spreads
# over the stiffer one, and the centres approach each other as alpha grows; the paper sees
# engulfment beyond alpha ~ 0.69. Here alpha = 0.3 about gamma_bar = 1 (gamma^1 = 1.3,
# gamma^2 = 0.7), D~ = D r_min l / gamma_bar = 0.072 as in the paper, l~ = 0.1 (coarse mesh:
# see yaml/doublet.yaml), kappa~ = 0.01, xi~ = 1e-3. Sweep alpha with
# postproc/doublet_study.py asymmetry.
time:
  end: 30.0
  output_interval: 0.5
  equilibrium_speed: 3.0e-4  # shape at rest (docs/user-guide.md)
integrator:
  method: ida
  relative_tolerance: 1.0e-4
  absolute_tolerance: 1.0e-6
adhesion:
  depth: 2.4     # D = 0.072 / (0.3 * 0.1)
  width: 0.1
  r_min: 0.3
  skin: 0.1
cells:
  - center: [-1.2, 0.0, 0.0]
    radius: 1.0
    level: 2
    tension: 1.3   # gamma^1
    bending_modulus: 0.01
    viscosity: 1.0
    friction: 0.001
  - center: [1.2, 0.0, 0.0]
    radius: 1.0
    level: 2
    tension: 0.7   # gamma^2
    bending_modulus: 0.01
    viscosity: 1.0
    friction: 0.001
output: asymmetric_doublet.h5
