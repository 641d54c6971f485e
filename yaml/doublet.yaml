# The README's default scenario: two identical cells placed within the interaction range
# without touching adhere and come to rest (paper Sec. 3.2, Fig. 4A-D).
#
# Nondimensional parameters (paper notation; ell = cell radius = 1, gamma_bar = 1, eta = 1,
# so times are in tau = eta / gamma_bar):
#   D~ = D r_min l / gamma_bar = 0.1     -> D = 0.1 / (0.3 * 0.1) = 3.333...
#   l~ = l / ell = 0.1, r_min~ = 3 l~ = 0.3 (the potential vanishes beyond r_min + 3 l = 0.6)
#   kappa~ = kappa / (gamma_bar ell^2) = 0.01, xi~ = xi ell^2 / eta = 1e-3
# Spherical-cap theory (postproc/activesurf/doublet_theory.py, beta = 10.69): contact
# fraction 0.211, pressure 1.875 gamma_bar / ell. This coarse mesh (level 2, h ~ 0.3 = 3 l)
# gives 0.200 and 1.871 at rest, in about a minute (docs/validation.md).
#
# Finer studies: the paper's l~ = 0.04 needs the interaction points closer than l, i.e.
# level >= 3 (--set cells.0.level=3 --set cells.1.level=3 --set adhesion.width=0.04 ...);
# on a coarser mesh the patch wrinkles and the surfaces end up intersecting, which the run
# detects and stops at (docs/user-guide.md).
time:
  end: 30.0
  output_interval: 0.5
  # Rest: no point of either limit surface moves normal to itself faster than this, each
  # cell's rigid motion removed (docs/user-guide.md). The slow tangential creep of the
  # vertices on this coarse mesh (~1e-3) does not count; at 3e-4 the contact area and the
  # pressure change by < 1e-3 per tau.
  equilibrium_speed: 3.0e-4
integrator:
  method: ida
  relative_tolerance: 1.0e-4
  absolute_tolerance: 1.0e-6
adhesion:
  depth: 3.3333333333333335   # D
  width: 0.1                  # l
  r_min: 0.3                  # r_min = 3 l
  skin: 0.1                   # contact-list margin
  quadrature_points: 12       # interaction quadrature, independent of the mechanics rule
cells:
  - center: [-1.2, 0.0, 0.0]  # gap 0.4: inside the cut-off 0.6, not touching
    radius: 1.0
    level: 2
    tension: 1.0
    bending_modulus: 0.01
    viscosity: 1.0
    friction: 0.001
  - center: [1.2, 0.0, 0.0]
    radius: 1.0
    level: 2
    tension: 1.0
    bending_modulus: 0.01
    viscosity: 1.0
    friction: 0.001
output: doublet.h5
