"""Growing aggregates (paper Sec. 3.4, Fig. 6): per frame the largest centre-to-centre
distance between living cells (6B), their mean reduced volume (6C), and snapshots of the
limit surfaces coloured by generation or id."""
import numpy as np

from activesurf.trajectory import reduced_volume


def volume_centroid(points, triangles):
    """Centroid of the volume enclosed by a closed, outward-oriented triangulation."""
    a, b, c = (points[triangles[:, k]] for k in range(3))
    o = points.mean(axis=0)
    v = np.einsum("ij,ij->i", a - o, np.cross(b - o, c - o)) / 6
    return o + (v[:, None] * (a + b + c - 3 * o) / 4).sum(axis=0) / v.sum()


def cell_centres(tr, frame):
    """{cell id: volume centroid of its limit surface} of the cells living in `frame`."""
    return {c["id"]: volume_centroid(c["surface_positions"][row], c["surface_triangles"]) for c, row in tr.living(frame)}


def largest_distance(tr):
    """Per frame, the largest distance between the centres of two living cells (0 for one cell)."""
    out = []
    for f in range(tr.frames):
        x = np.array(list(cell_centres(tr, f).values()))
        d = np.linalg.norm(x[:, None, :] - x[None, :, :], axis=-1) if len(x) > 1 else np.zeros((1, 1))
        out.append(d.max())
    return np.array(out)


def mean_reduced_volume(tr):
    """Per frame, the mean over the living cells of v = 6 sqrt(pi) V / A^(3/2)."""
    return np.array([np.mean([reduced_volume(c["volume"][row], c["area"][row]) for c, row in tr.living(f)])
                     for f in range(tr.frames)])


def cell_counts(tr):
    return np.array([len(tr.living(f)) for f in range(tr.frames)])


def frame_near(tr, t):
    """The index of the frame whose time is closest to t."""
    return int(np.argmin(np.abs(tr.time - t)))


def plot_snapshot(ax, tr, frame, colour_by="generation"):
    """Draws the limit surfaces of the cells living in `frame` on a 3D axes, one colour per
    generation (or per id); returns {cell id: colour index}."""
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    palette = plt.get_cmap("tab10")
    used = {}
    everything = []
    for c, row in tr.living(frame):
        x = c["surface_positions"][row]
        key = c["generation"] if colour_by == "generation" else c["id"]
        used[c["id"]] = key
        ax.add_collection3d(Poly3DCollection(x[c["surface_triangles"]], facecolor=palette(key % 10),
                                             edgecolor="none", alpha=0.9))
        everything.append(x)
    x = np.concatenate(everything)
    centre, half = x.mean(axis=0), 0.55 * np.ptp(x, axis=0).max()
    for set_lim, k in ((ax.set_xlim, 0), (ax.set_ylim, 1), (ax.set_zlim, 2)):
        set_lim(centre[k] - half, centre[k] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.set_axis_off()
    ax.set_title(f"t = {tr.time[frame]:.3g}, {len(used)} cells")
    return used
