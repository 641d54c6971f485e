"""Epithelial sheets (paper Sec. 3.3, Fig. 5): per-cell shape observables of a frame and the
three simple theories of the apico-basal to lateral area ratio.

Observables of cell I (its limit surface, as written in the trajectory):
  v        reduced volume 6 sqrt(pi) V / A^(3/2) (5B);
  A_l      lateral area: the part of the surface that adheres, defined here as the area of
           the surface triangles whose centroid lies within `contact_distance` of another
           cell's surface (default r_min + l, where the Morse potential still has 60 % of its
           depth; the adhering faces sit at d* = r_min - l ln 2 from each other);
  A_ab     apical and basal area, each half the rest: A_ab = (A - A_l) / 2; the ratio of 5E is
           2 A_ab / A_l;
  a, h_c   the hexagonal prism of the same areas: a = sqrt(2 A_ab / (3 sqrt 3)),
           h_c = A_l / (6 a); aspect ratio a / h_c (5E inset);
  P        the shape polarity, Eq. 41: the centroid of the surface minus the centroid of the
           enclosed volume; P_z its component normal to the sheet's initial plane (5G).
Inner cells: those with six neighbours on the initial lattice (16 of a 6 x 6 sheet).
"""
import numpy as np
import yaml

from activesurf.aggregate import volume_centroid
from activesurf.trajectory import reduced_volume


def triangle_areas(points, triangles):
    a, b, c = (points[triangles[:, k]] for k in range(3))
    return 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)


def polarity(points, triangles):
    """Eq. 41: area-weighted centroid of the surface minus the centroid of its volume."""
    areas = triangle_areas(points, triangles)
    centres = points[triangles].mean(axis=1)
    return (areas[:, None] * centres).sum(axis=0) / areas.sum() - volume_centroid(points, triangles)


def contact_masks(surfaces, contact_distance):
    """Per cell (surfaces: list of (points, triangles)), which of its triangles have their
    centroid within contact_distance of a point of another cell's surface."""
    boxes = [(p.min(axis=0) - contact_distance, p.max(axis=0) + contact_distance) for p, _ in surfaces]
    out = []
    for i, (p, t) in enumerate(surfaces):
        centres = p[t].mean(axis=1)
        near = np.zeros(len(t), dtype=bool)
        for j, (q, _) in enumerate(surfaces):
            lo, hi = boxes[j]
            if j == i or np.any(boxes[i][0] > hi) or np.any(boxes[i][1] < lo):
                continue
            for chunk in range(0, len(centres), 512):
                c = centres[chunk:chunk + 512]
                d2 = ((c[:, None, :] - q[None, :, :]) ** 2).sum(axis=-1).min(axis=1)
                near[chunk:chunk + 512] |= d2 <= contact_distance**2
        out.append(near)
    return out


def lateral_areas(surfaces, contact_distance):
    """Per cell, the area of its triangles in contact (contact_masks)."""
    return np.array([triangle_areas(p, t)[near].sum()
                     for (p, t), near in zip(surfaces, contact_masks(surfaces, contact_distance))])


def inner_cells(centres, spacing):
    """Indices of the cells with six lattice neighbours (within 1.1 spacing)."""
    x = np.asarray(centres)
    d = np.linalg.norm(x[:, None, :] - x[None, :, :], axis=-1)
    return np.flatnonzero(((d > 0) & (d < 1.1 * spacing)).sum(axis=1) == 6)


def adhesion_lengths(tr):
    """(l, r_min) of a run's adhesion, from its stored configuration (r_min defaults to 3 l);
    (1, 3) without adhesion."""
    a = (yaml.safe_load(tr.configuration) or {}).get("adhesion") or {}
    width = float(a.get("width", 1))
    return width, float(a.get("r_min", 3 * width))


def run_parameters(tr):
    """(D~, r_min / l, r_min + l) of a run, from its stored configuration (r_min + l: the
    default contact distance of the lateral area)."""
    cfg = yaml.safe_load(tr.configuration)
    depth = float((cfg.get("adhesion") or {}).get("depth", 0))
    width, r_min = adhesion_lengths(tr)
    gamma = float(cfg["cells"][0].get("tension", 1.0))
    return depth * r_min * width / gamma, r_min / width, r_min + width


def frame_observables(tr, frame, contact_distance, origin=None):
    """{name: array over the cells living in `frame`, by increasing id}: id, v, area, A_l,
    ratio (2 A_ab / A_l), aspect (a / h_c), P_z, and inner (bool, from frame 0's centres).
    Frame 0 is that of `origin` when given: the first file of a run continued in another."""
    living = tr.living(frame)
    surfaces = [(c["surface_positions"][row], c["surface_triangles"]) for c, row in living]
    A = np.array([c["area"][row] for c, row in living])
    V = np.array([c["volume"][row] for c, row in living])
    A_l = lateral_areas(surfaces, contact_distance)
    A_ab = 0.5 * (A - A_l)
    with np.errstate(divide="ignore", invalid="ignore"):
        a = np.sqrt(2 * A_ab / (3 * np.sqrt(3)))
        h_c = A_l / (6 * a)
        ratio = 2 * A_ab / A_l
        aspect = a / h_c
    # The sheet's plane: the initial centres' best-fit plane normal (z for a flat lattice).
    first = [volume_centroid(c["surface_positions"][row], c["surface_triangles"]) for c, row in (origin or tr).living(0)]
    x0 = np.asarray(first)
    if len(x0) < 3:
        raise ValueError(f"frame 0 has {len(x0)} cell(s): not a sheet (its plane and lattice need three or more)")
    normal = np.linalg.svd(x0 - x0.mean(axis=0))[2][-1]
    normal *= np.sign(normal[2]) if normal[2] != 0 else 1.0
    P = np.array([polarity(p, t) for p, t in surfaces])
    spacing = np.sort(np.linalg.norm(x0[:, None] - x0[None], axis=-1), axis=1)[:, 1].min()
    inner = np.zeros(len(living), dtype=bool)
    inner[inner_cells(x0, spacing)] = True
    return {"id": np.array([c["id"] for c, _ in living]), "v": reduced_volume(V, A), "area": A, "A_l": A_l,
            "ratio": ratio, "aspect": aspect, "P_z": P @ normal, "inner": inner}


# --- The simple theories of 5E (docs/validation.md derives them) -------------------------
# Each cell of volume V0 = 4 pi / 3 (ell = 1) has apical and basal faces at tension
# gamma_ab = 1 and lateral faces at gamma_l = 1 - beta D~ / 2 (the adhesion lowers the
# lateral tension, as in the doublet); its free energy F = 2 gamma_ab A_ab + gamma_l A_l is
# minimised at fixed volume.
V0 = 4 * np.pi / 3


def prism_ratio(gamma_l):
    """Hexagonal prism of side a and height h: minimising 3 sqrt3 a^2 + gamma_l 4 V0 / (sqrt3 a)
    gives a^3 = 2 gamma_l V0 / 9, so 2 A_ab / A_l = gamma_l / 2 exactly."""
    return 0.5 * np.asarray(gamma_l, dtype=float)


# The capped bodies: a footprint of size s (a disc of radius s, or a hexagon of side s), a
# height h fixed by the volume, and on each end a spherical cap of angle theta over the disc
# of the footprint's area (the cap's radius of curvature R = r / sin theta).
_BODIES = {
    "cylinder": (lambda r: np.pi * r**2, lambda r, h: 2 * np.pi * r * h),
    "prism": (lambda a: 1.5 * np.sqrt(3) * a**2, lambda a, h: 6 * a * h),
}


def capped_shape(body, s, theta):
    """(cap area, lateral area, height) of the capped body ('cylinder' or 'prism')."""
    footprint_of, lateral_of = _BODIES[body]
    area = footprint_of(s)
    r = np.sqrt(area / np.pi)
    R = r / np.maximum(np.sin(theta), 1e-12)
    c = np.cos(theta)
    cap_area = 2 * np.pi * R**2 * (1 - c)
    cap_volume = np.pi * R**3 * (2 - 3 * c + c**3) / 3
    h = (V0 - 2 * cap_volume) / area
    return cap_area, lateral_of(s, h), h


def capped_energy(body, gamma_l, s, theta):
    """F = 2 gamma_ab A_cap + gamma_l A_l at volume V0 (inf where the caps alone exceed it)."""
    cap_area, A_l, h = capped_shape(body, s, theta)
    return np.where(h > 0, 2 * cap_area + gamma_l * A_l, np.inf)


def capped_minimum(body, gamma_l):
    """(s, theta) minimising capped_energy: a grid over 0.05 <= s <= 1.5, 0 < theta < pi / 2,
    refined around its minimum eight times (F is smooth with one minimum where h > 0)."""
    s_lo, s_hi = 0.05, 1.5
    t_lo, t_hi = 1e-6, 0.5 * np.pi - 1e-6
    for _ in range(8):
        S, T = np.meshgrid(np.linspace(s_lo, s_hi, 81), np.linspace(t_lo, t_hi, 81), indexing="ij")
        F = capped_energy(body, gamma_l, S, T)
        i, j = np.unravel_index(np.argmin(F), F.shape)
        ds, dt = (s_hi - s_lo) / 20, (t_hi - t_lo) / 20
        s_lo, s_hi = max(0.05, S[i, j] - ds), S[i, j] + ds
        t_lo, t_hi = max(1e-6, T[i, j] - dt), min(0.5 * np.pi - 1e-6, T[i, j] + dt)
    return float(S[i, j]), float(T[i, j])


def capped_ratio(body, gamma_l):
    """2 A_ab / A_l of the capped body at its minimum, per value of gamma_l."""
    out = []
    for g in np.atleast_1d(gamma_l):
        cap_area, A_l, _ = capped_shape(body, *capped_minimum(body, g))
        out.append(2 * cap_area / A_l)
    return np.array(out)
