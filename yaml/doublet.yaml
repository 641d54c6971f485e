# Two identical cells placed within the interaction range without touching, adhering
# (paper Sec. 3.2). Nondimensional: l~ = l / ell, r_min~ = 3 l~, D~ = D r_min l / gamma_bar,
# kappa~ = kappa / (gamma_bar ell^2), xi~ = xi ell^2 / eta = 1e-3. Here D~ = 0.1, l~ = 0.04
# (Fig. 4A), kappa~ = 0.01, ell = gamma_bar = eta = 1, so D = D~ / (r_min l) = 20.83.
# WORK IN PROGRESS (issue 5): the mesh below is too coarse to resolve l; a study of
# resolution, equilibrium and the intersection guard is still to come.
time:
  end: 20.0
  output_interval: 0.5
  equilibrium_speed: 1.0e-4
integrator:
  method: ida
  relative_tolerance: 1.0e-5
  absolute_tolerance: 1.0e-7
adhesion:
  depth: 20.833333333333332   # D
  width: 0.04                 # l
  r_min: 0.12                 # r_min = 3 l
  skin: 0.04                  # contact-list margin
  quadrature_points: 12       # interaction quadrature, independent of the mechanics rule
cells:
  - center: [-1.08, 0.0, 0.0]  # gap 0.16, inside the cut-off r_min + 3 l = 0.24
    radius: 1.0
    level: 3
    tension: 1.0
    bending_modulus: 0.01
    viscosity: 1.0
    friction: 0.001
  - center: [1.08, 0.0, 0.0]
    radius: 1.0
    level: 3
    tension: 1.0
    bending_modulus: 0.01
    viscosity: 1.0
    friction: 0.001
output: doublet.h5
