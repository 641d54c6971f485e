"""Named observables of one frame of a trajectory: the columns of activesurf-sweep's
summary.csv (of the last frame, docs/user-guide.md, Sweeps) and of `activesurf-plot series`
(of every frame). Each is a number computed from the file alone.

  time                     the frame's time [tau]
  cells                    cells living in it
  steps                    integrator steps to it (the /statistics row)
  contact_fraction         A_contact / A (energy-equivalent contact area, docs/output-format.md)
  pressure                 P, the volume constraint's multiplier [gamma_bar / ell]
  reduced_volume           v = 6 sqrt(pi) V / A^(3/2)
  largest_centre_distance  the largest distance between the volume centroids of two living
                           cells, over r0 = the mean volume-equivalent radius of frame 0's cells
  mean_speed               area-weighted mean |velocity| over the limit surfaces [ell / tau]
  pressure_rate            dP/dt over the output interval before the frame, mean over the
                           cells living at both ends [gamma_bar / (ell tau)]: how far from
                           rest P still is
  edge_length              mean control-net edge length h of the living cells [ell] (the mesh
                           size of a convergence study)
  aspect_ratio             the worst control-triangle aspect ratio over the living cells
                           (longest edge / (2 sqrt(3) inradius), 1 = equilateral): the
                           remeshing criterion
  contact_roughness        RMS distance of each cell's contact region (its limit-surface triangles
                           within r_min + l of another cell) from the region's best-fit plane,
                           area-weighted, mean over the cells with contact [ell]: ~0 for the
                           doublet's flat contact face, of the fold's size once it buckles (Fig. 4A)
  sheet_ratio              2 A_ab / A_l, mean over the sheet's inner cells (activesurf.sheet)
  sheet_polarity           <|P_z|> over the inner cells [ell] (activesurf.sheet)

The per-cell ones (contact_fraction, pressure, reduced_volume) are means over the living
cells; NAME:ID gives cell ID's value instead (e.g. pressure:1 for the second cell of a
doublet).
"""
import numpy as np
import yaml

from activesurf import sheet
from activesurf.aggregate import cell_centres
from activesurf.trajectory import edge_lengths, reduced_volume, worst_aspect_ratio

PER_CELL = {
    "contact_fraction": lambda c, r: c["contact_area"][r] / c["area"][r],
    "pressure": lambda c, r: c["pressure"][r],
    "reduced_volume": lambda c, r: reduced_volume(c["volume"][r], c["area"][r]),
}


def _largest_centre_distance(tr, f, origin):
    x = np.array(list(cell_centres(tr, f).values()))
    if len(x) < 2:
        return 0.0
    r0 = np.mean([(3 * c["volume"][row] / (4 * np.pi)) ** (1 / 3) for c, row in origin.living(0)])
    return float(np.linalg.norm(x[:, None] - x[None], axis=-1).max() / r0)


def _mean_speed(tr, f):
    speed = area = 0.0
    for c, row in tr.living(f):
        x, v, t = c["surface_positions"][row], c["surface_velocities"][row], c["surface_triangles"]
        a = sheet.triangle_areas(x, t)
        speed += float((a * np.linalg.norm(v[t].mean(axis=1), axis=1)).sum())
        area += float(a.sum())
    return speed / area


def _pressure_rate(tr, f):
    if f < 1:
        raise ValueError("pressure_rate needs the frame before")
    dt = float(tr.time[f] - tr.time[f - 1])
    before = {c["id"]: c["pressure"][r] for c, r in tr.living(f - 1)}
    rates = [(c["pressure"][r] - before[c["id"]]) / dt for c, r in tr.living(f) if c["id"] in before]
    if not rates:
        raise ValueError(f"pressure_rate: no cell lives in both frames {f - 1} and {f}")
    return float(np.mean(rates))


def _edge_length(tr, f):
    lengths = [edge_lengths(c["triangles"], c["positions"][row]) for c, row in tr.living(f)]
    return float(np.concatenate(lengths).mean())


def _adhesion_lengths(tr):
    """(l, r_min) of the run's adhesion; refuses a run without one."""
    if not (yaml.safe_load(tr.configuration) or {}).get("adhesion"):
        raise ValueError("the sheet observables need a scenario with adhesion")
    return sheet.adhesion_lengths(tr)


def _contact_distance(tr):
    """r_min + l of the run's adhesion (activesurf.sheet: where the potential keeps 60 % of its depth)."""
    width, r_min = _adhesion_lengths(tr)
    return r_min + width


def _contact_roughness(tr, f):
    surfaces = [(c["surface_positions"][row], c["surface_triangles"]) for c, row in tr.living(f)]
    values = []
    for (p, t), near in zip(surfaces, sheet.contact_masks(surfaces, _contact_distance(tr))):
        if near.sum() < 3:
            continue
        x, w = p[t][near].mean(axis=1), sheet.triangle_areas(p, t)[near]
        mean = (w[:, None] * x).sum(axis=0) / w.sum()
        normal = np.linalg.svd((x - mean) * np.sqrt(w)[:, None], full_matrices=False)[2][-1]
        values.append(np.sqrt((w * ((x - mean) @ normal) ** 2).sum() / w.sum()))
    if not values:
        raise ValueError("no cell has a contact region")
    return float(np.mean(values))


def _ray_crossing(points, triangles, origin, direction):
    """The smallest t > 0 at which origin + t direction crosses the triangulated surface
    (Moller-Trumbore over all triangles); +inf where it does not."""
    p0, p1, p2 = (points[triangles[:, k]] for k in range(3))
    e1, e2 = p1 - p0, p2 - p0
    h = np.cross(direction, e2)
    a = np.einsum("ij,ij->i", e1, h)
    ok = np.abs(a) > 1e-14
    f = np.where(ok, 1.0 / np.where(ok, a, 1.0), 0.0)
    s = origin - p0
    u = f * np.einsum("ij,ij->i", s, h)
    q = np.cross(s, e1)
    v = f * (q @ direction)
    t = f * np.einsum("ij,ij->i", e2, q)
    hit = ok & (u >= -1e-12) & (v >= -1e-12) & (u + v <= 1 + 1e-12) & (t > 0)
    return float(t[hit].min()) if hit.any() else np.inf


def _contact_gap(tr, f):
    width, r_min = _adhesion_lengths(tr)
    reach = r_min + 3 * width
    living = {c["id"]: (c["surface_positions"][row], c["surface_triangles"]) for c, row in tr.living(f)}
    centres = cell_centres(tr, f)
    # Each surface lies within its largest distance from its centroid: pairs farther apart
    # than the two radii and the potential's range cannot be in contact (no ray casting).
    radius = {i: np.linalg.norm(p - centres[i], axis=1).max() for i, (p, _) in living.items()}
    ids = sorted(living)
    gaps = []
    for k, i in enumerate(ids):
        for j in ids[k + 1:]:
            axis = centres[j] - centres[i]
            distance = np.linalg.norm(axis)
            if distance > radius[i] + radius[j] + reach:
                continue
            u = axis / distance
            gap = distance - _ray_crossing(*living[i], centres[i], u) - _ray_crossing(*living[j], centres[j], -u)
            if gap < reach:
                gaps.append(gap)
    if not gaps:
        raise ValueError("no two cells within the potential's range along the line of their centres")
    return float(np.mean(gaps))


def _inner_sheet(tr, f, origin, name):
    obs = sheet.frame_observables(tr, f, _contact_distance(tr), origin)
    inner = obs["inner"]
    if not inner.any():
        raise ValueError("no inner cells (six lattice neighbours in frame 0): not a sheet")
    values = obs["ratio"] if name == "sheet_ratio" else np.abs(obs["P_z"])
    return float(values[inner].mean())


# g(trajectory, frame, origin): origin is the trajectory whose frame 0 is the run's start.
WHOLE_RUN = {
    "time": lambda tr, f, origin: float(tr.time[f]),
    "cells": lambda tr, f, origin: len(tr.living(f)),
    "steps": lambda tr, f, origin: int(tr.statistics[f][0]),
    "largest_centre_distance": _largest_centre_distance,
    "mean_speed": lambda tr, f, origin: _mean_speed(tr, f),
    "pressure_rate": lambda tr, f, origin: _pressure_rate(tr, f),
    "edge_length": lambda tr, f, origin: _edge_length(tr, f),
    "aspect_ratio": lambda tr, f, origin: max(worst_aspect_ratio(c["triangles"], c["positions"][row])
                                              for c, row in tr.living(f)),
    "contact_roughness": lambda tr, f, origin: _contact_roughness(tr, f),
    "contact_gap": lambda tr, f, origin: _contact_gap(tr, f),
    "sheet_ratio": lambda tr, f, origin: _inner_sheet(tr, f, origin, "sheet_ratio"),
    "sheet_polarity": lambda tr, f, origin: _inner_sheet(tr, f, origin, "sheet_polarity"),
}

NAMES = list(WHOLE_RUN) + list(PER_CELL)


def check_name(name):
    """None if `name` is an observable (NAME or NAME:ID for a per-cell one), else why not."""
    base, _, cell = name.partition(":")
    if base not in WHOLE_RUN and base not in PER_CELL:
        return f"unknown observable '{base}' (one of: {', '.join(NAMES)})"
    if cell and (base not in PER_CELL or not cell.isdigit()):
        return f"'{name}': only {', '.join(PER_CELL)} take ':ID', a cell id (integer >= 0)"
    return None


def at_frame(tr, names, frame, origin=None):
    """{name: value} of frame `frame` of Trajectory `tr`; frame 0 (the start, for r0 and the
    sheet's lattice) is `origin`'s when given: the first file of a run continued in `tr`."""
    if not 0 <= frame < tr.frames:
        raise ValueError(f"frame {frame} is not in [0, {tr.frames})")
    origin = origin or tr
    out = {}
    living = tr.living(frame)
    for name in names:
        base, _, cell = name.partition(":")
        if base in WHOLE_RUN:
            out[name] = WHOLE_RUN[base](tr, frame, origin)
            continue
        rows = [(c, r) for c, r in living if not cell or c["id"] == int(cell)]
        if not rows:
            raise ValueError(f"observable {name}: no cell {cell} in frame {frame}")
        out[name] = float(np.mean([PER_CELL[base](c, r) for c, r in rows]))
    return out


def last_frame(tr, names, origin=None):
    """at_frame of the last frame (the sweep summary's row)."""
    return at_frame(tr, names, tr.frames - 1, origin)
