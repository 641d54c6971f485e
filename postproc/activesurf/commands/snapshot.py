"""A 3D picture of one frame of any trajectory, each cell in its own colour or by a field.

The limit surfaces of the cells living in that frame, as simulated.

Usage: activesurf-plot snapshot RUN.h5 [--frame N | --time T] [--field NAME] [--view ELEV AZIM] [--png FILE]
  --frame N     frame index (negative counts from the end; default: the last frame)
  --time T      the frame nearest to time T [tau] instead
  --field NAME  colour by a per-cell scalar (pressure, volume, area, energy, adhesion_energy,
                contact_area, reduced_volume, generation) or by the surface speed |v| per
                triangle (speed); default: one colour per cell id
Prints one line per cell drawn (id, triangles, the field's value or range) and the file written.
"""
import argparse
import sys

import numpy as np

from activesurf.commands import open_or_exit
from activesurf.trajectory import COLUMNS, Trajectory, reduced_volume

PER_CELL = COLUMNS + ["reduced_volume", "generation"]
FIELDS = PER_CELL + ["speed"]


def cell_field(cell, row, field):
    """The value of a per-cell field for one living cell in one of its rows."""
    if field == "reduced_volume":
        return float(reduced_volume(cell["volume"][row], cell["area"][row]))
    if field == "generation":
        return float(cell["generation"])
    return float(cell[field][row])


def surface_of(cell, row):
    """The cell's limit surface in that row: triangle corner positions (T x 3 x 3)."""
    if cell["surface_positions"] is None:
        raise ValueError(f"cell {cell['id']}: this file has no limit-surface datasets (written before they existed)")
    return cell["surface_positions"][row][cell["surface_triangles"]]


def shaded(tris, rgba, light=(0.3, -0.5, 0.8)):
    """The colours dimmed by the angle between each triangle's normal and a fixed light, so
    that shapes read as shapes (matplotlib 3.6 does not shade a Poly3DCollection)."""
    n = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
    lit = 0.45 + 0.55 * np.abs(n @ (np.asarray(light) / np.linalg.norm(light)))
    out = np.array(rgba, dtype=float)
    out[:, :3] *= lit[:, None]
    return out


def draw(ax, tr, frame, field=None):
    """Draws the cells living in `frame` on a 3D axes. Returns, per cell id, what was drawn:
    {"triangles": T x 3 x 3 corners, "value": the per-cell value or per-triangle speeds
    (None without a field), "colour": RGBA per triangle before shading}."""
    import matplotlib.pyplot as plt
    from matplotlib import colors
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    living = tr.living(frame)
    if not living:
        raise ValueError(f"frame {frame}: no living cells")
    values = {}
    for c, row in living:
        if field == "speed":
            v = c["surface_velocities"][row]
            values[c["id"]] = np.linalg.norm(v, axis=1)[c["surface_triangles"]].mean(axis=1)
        elif field is not None:
            values[c["id"]] = cell_field(c, row, field)
    cmap = plt.get_cmap("viridis")
    if field is not None:
        everything = np.concatenate([np.atleast_1d(v) for v in values.values()])
        low, high = float(everything.min()), float(everything.max())
        norm = colors.Normalize(low, high if high > low else low + 1)
    palette = plt.get_cmap("tab10")
    drawn = {}
    corners = []
    for c, row in living:
        tris = surface_of(c, row)
        if field is None:
            rgba = np.tile(palette(c["id"] % 10), (len(tris), 1))
        else:
            rgba = cmap(norm(np.broadcast_to(values[c["id"]], (len(tris),))))
        ax.add_collection3d(Poly3DCollection(tris, facecolors=shaded(tris, rgba), edgecolor="none"))
        drawn[c["id"]] = {"triangles": tris, "value": values.get(c["id"]), "colour": rgba}
        corners.append(tris.reshape(-1, 3))
    x = np.concatenate(corners)
    centre, half = (x.max(axis=0) + x.min(axis=0)) / 2, 0.55 * np.ptp(x, axis=0).max()
    for set_lim, k in ((ax.set_xlim, 0), (ax.set_ylim, 1), (ax.set_zlim, 2)):
        set_lim(centre[k] - half, centre[k] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.set_axis_off()
    if field is not None:
        bar = plt.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=cmap), ax=ax, shrink=0.7)
        bar.set_label(field)
    ax.set_title(f"t = {tr.time[frame]:.4g}, {len(drawn)} cell{'s' if len(drawn) != 1 else ''}")
    return drawn


def main(argv=None):
    ap = argparse.ArgumentParser(prog="activesurf-plot snapshot", description=__doc__.splitlines()[0])
    ap.add_argument("run")
    which = ap.add_mutually_exclusive_group()
    which.add_argument("--frame", type=int, default=-1)
    which.add_argument("--time", type=float)
    ap.add_argument("--field", choices=FIELDS)
    ap.add_argument("--view", type=float, nargs=2, metavar=("ELEV", "AZIM"), default=(20.0, -60.0))
    ap.add_argument("--png", default="snapshot.png")
    args = ap.parse_args(argv)
    tr = open_or_exit("snapshot", args.run, Trajectory)
    frame = int(np.argmin(np.abs(tr.time - args.time))) if args.time is not None else args.frame
    if not -tr.frames <= frame < tr.frames:
        sys.exit(f"activesurf-plot snapshot: {args.run}: --frame {frame}: the file has frames 0 to {tr.frames - 1}")
    frame %= tr.frames
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(5, 5))
    ax = fig.add_subplot(projection="3d")
    ax.view_init(*args.view)
    try:
        drawn = draw(ax, tr, frame, args.field)
    except ValueError as e:
        sys.exit(f"activesurf-plot snapshot: {args.run}: {e}")
    print(f"{args.run}: frame {frame} (t = {tr.time[frame]:.6g})")
    for cid, d in drawn.items():
        value = ""
        if d["value"] is not None:
            v = np.atleast_1d(d["value"])
            value = f", {args.field} {v[0]:.6g}" if v.size == 1 else f", {args.field} {v.min():.6g} to {v.max():.6g}"
        print(f"cell {cid}: {len(d['triangles'])} triangles{value}")
    fig.savefig(args.png, dpi=120)
    plt.close(fig)
    print(f"wrote {args.png}")
    return 0
