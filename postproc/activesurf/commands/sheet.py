"""Epithelial sheets (paper Fig. 5), from relaxed sheet runs at several D~, the last frame
of each: box plots against D~ of

  volume     the reduced volume v of every cell (Fig. 5B)
  areas      2 A_ab / A_l of the inner cells with the three simple theories (prism, cylinder
             with caps, prism with caps) and, inset, their aspect ratio a / h_c (Fig. 5E)
  polarity   P_z and |P_z| of every cell (Fig. 5G)

Usage: activesurf-plot sheet volume|areas|polarity RUN.h5 [RUN.h5 ...]
           [--contact-distance d] [--png FILE] [--table]
D~ = D r_min l / gamma_bar is read from each file's stored configuration (gamma_bar: the
first cell's tension); the lateral area counts the surface within --contact-distance
(default r_min + l) of another cell (activesurf/sheet.py). --table prints the medians.
"""
import argparse

import numpy as np

from activesurf import sheet
from activesurf.doublet_theory import beta
from activesurf.figures import save_and_report
from activesurf.trajectory import Trajectory


def observables(paths, contact_distance):
    out = []
    for p in paths:
        tr = Trajectory(p)
        d_tilde, ratio_rl, default_distance = sheet.run_parameters(tr)
        obs = sheet.frame_observables(tr, tr.frames - 1, contact_distance or default_distance)
        out.append((d_tilde, ratio_rl, obs, tr.time[-1]))
    return sorted(out, key=lambda r: r[0])


def main(argv=None):
    ap = argparse.ArgumentParser(prog="activesurf-plot sheet", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("figure", choices=["volume", "areas", "polarity"])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--contact-distance", type=float, default=None)
    ap.add_argument("--png", default=None)
    ap.add_argument("--table", action="store_true")
    args = ap.parse_args(argv)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    data = observables(args.runs, args.contact_distance)
    d = np.array([r[0] for r in data])
    width = 0.6 * (np.min(np.diff(d)) if len(d) > 1 else 0.02)
    fig, ax = plt.subplots(figsize=(6, 4))
    if args.figure == "volume":
        series = [r[2]["v"] for r in data]
        ax.boxplot(series, positions=d, widths=width, manage_ticks=False)
        ax.set_ylabel("reduced volume v")
    elif args.figure == "areas":
        series = [r[2]["ratio"][r[2]["inner"]] for r in data]
        ax.boxplot(series, positions=d, widths=width, manage_ticks=False)
        # The capped theories diverge as D~ -> 0 (no lateral face): draw them from half the
        # smallest D~ run and scale the axis to the data.
        grid = np.linspace(0.5 * d.min(), d.max() + 0.5 * d.min(), 60)
        gamma_l = 1 - beta(data[0][1]) * grid / 2
        ax.plot(grid, sheet.prism_ratio(gamma_l), label="hexagonal prism")
        ax.plot(grid, sheet.capped_ratio("cylinder", gamma_l), label="cylinder + caps")
        ax.plot(grid, sheet.capped_ratio("prism", gamma_l), label="prism + caps")
        ax.set_ylim(0, 1.3 * max(np.max(s) for s in series))
        ax.set_ylabel(r"$2A^{ab}/A^{l}$ (inner cells)")
        ax.legend(loc="lower left", fontsize=8)
        inset = ax.inset_axes([0.62, 0.58, 0.35, 0.35])
        inset.boxplot([r[2]["aspect"][r[2]["inner"]] for r in data], positions=d, widths=width, manage_ticks=False)
        inset.set_title(r"$a/h_c$", fontsize=8)
    else:
        series = [r[2]["P_z"] for r in data]
        ax.boxplot(series, positions=d, widths=width, manage_ticks=False)
        ax.plot(d, [np.mean(np.abs(s)) for s in series], "o-", label=r"$\langle |P_z| \rangle$")
        ax.plot(d, [np.mean(s) for s in series], "s--", label=r"$\langle P_z \rangle$")
        ax.set_ylabel(r"$P_z$")
        ax.legend()
    ax.set_xlabel(r"$\tilde D$")
    if args.table:
        for (dt, _, obs, t), s in zip(data, series):
            print(f"D~ = {dt:.4g} (t = {t:g}): median {np.median(s):.4g}, mean {np.mean(s):.4g}, "
                  f"min {np.min(s):.4g}, max {np.max(s):.4g}, cells {len(s)}")
    png = args.png or f"sheet_{args.figure}.png"
    save_and_report(fig, png)
    return 0
