"""Reader and figure for the sphere-flow validation file written by activesurf-flow.

Layout (docs/output-format.md): /case_<k> (attribute kappa) with /case_<k>/convergence, an
(n_levels x 4) table of (level, h, error, gradient_error), and /case_<k>/level_<L>/
{positions, velocities, triangles}.
"""
import argparse

import h5py
import numpy as np

from activesurf.figures import save_and_report

from activesurf.convergence import observed_orders


def read_sphere_flow(path):
    """Returns a list of cases, each a dict with kappa and the arrays level, h, error, gradient_error."""
    cases = []
    with h5py.File(path, "r") as f:
        names = sorted((k for k in f.keys() if k.startswith("case_")), key=lambda k: int(k.split("_")[1]))
        if not names:
            raise ValueError(f"{path}: no case_<k> groups; is this an activesurf-flow file?")
        for name in names:
            g = f[name]
            table = np.asarray(g["convergence"])
            if table.ndim != 2 or table.shape[1] != 4:
                raise ValueError(f"{path}: {name}/convergence must be an (n x 4) table")
            cases.append({
                "kappa": float(g.attrs["kappa"]),
                "level": table[:, 0].astype(int),
                "h": table[:, 1],
                "error": table[:, 2],
                "gradient_error": table[:, 3],
            })
    return cases


def read_level(path, case, level):
    """Control positions, velocities (N x 3) and triangles (T x 3) of one case and level."""
    with h5py.File(path, "r") as f:
        g = f[f"case_{case}/level_{level}"]
        return np.asarray(g["positions"]), np.asarray(g["velocities"]), np.asarray(g["triangles"])


def plot_convergence(cases, png, radius=1.0):
    """Error against h/l on log axes (paper Fig. 3D), with an h^2 guide; writes a PNG and
    returns the drawn lines (activesurf.figures)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5, 4))
    for c in cases:
        hl = c["h"] / radius
        line, = ax.loglog(hl, c["error"], "o-", label=f"full, kappa~={c['kappa']:g}")
        ax.loglog(hl, c["gradient_error"], "s--", color=line.get_color(), alpha=0.6,
                  label=f"gradient-driven, kappa~={c['kappa']:g}")
    h = cases[0]["h"] / radius
    ref = cases[0]["gradient_error"][0] * (h / h[0]) ** 2
    ax.loglog(h, ref, "k:", label="h^2")
    ax.set_xlabel("h / l")
    ax.set_ylabel("relative L2 velocity error")
    ax.legend(fontsize=7)
    fig.tight_layout()
    return save_and_report(fig, png)


def main(argv=None):
    p = argparse.ArgumentParser(prog="activesurf-plot sphere-flow", description=__doc__.splitlines()[0])
    p.add_argument("file", help="HDF5 file written by activesurf-flow")
    p.add_argument("--png", default="sphere_flow_convergence.png", help="output figure")
    args = p.parse_args(argv)
    cases = read_sphere_flow(args.file)
    for c in cases:
        orders = observed_orders(c["h"], c["error"]) if len(c["h"]) > 1 else []
        print(f"kappa~ {c['kappa']:g}: errors {np.array2string(c['error'], precision=3)}, "
              f"orders {np.array2string(np.asarray(orders), precision=2)}")
    plot_convergence(cases, args.png)
    print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
