"""Growing aggregates (paper Fig. 6): one command per figure, for one or more runs.

  distance    largest centre-to-centre distance vs time (Fig. 6B; it jumps at divisions)
  volume      mean reduced volume <v> of the living cells vs time (Fig. 6C)
  snapshots   the limit surfaces at chosen times, cells coloured by id (or generation)

Usage: activesurf-plot aggregate distance RUN.h5 [RUN.h5 ...] [--per-cycle] [--png FILE]
       activesurf-plot aggregate volume RUN.h5 [RUN.h5 ...] [--per-cycle] [--png FILE]
       activesurf-plot aggregate snapshots RUN.h5 --times 0 5 10 [--colour generation] [--png FILE]
Times are in tau = eta / gamma_bar, lengths in the founder's radius; each run is labelled by
its file name and its cycle time t_D (from the configuration stored in the file).
"""
import argparse
import os
import re
import sys

from activesurf.aggregate import (cell_counts, frame_near, largest_distance, mean_reduced_volume,
                                  plot_snapshot)
from activesurf.commands import open_or_exit
from activesurf.figures import save_and_report
from activesurf.trajectory import Trajectory


def cycle_time(tr):
    m = re.search(r"cycle_time:\s*([0-9.eE+-]+)", tr.configuration)
    return float(m.group(1)) if m else None


def label(path, tr):
    t_d = cycle_time(tr)
    return os.path.basename(path) + (f" (t_D = {t_d:g} tau)" if t_d else "")


def plot_series(kind, runs, png, per_cycle=False):
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4))
    for path, tr in runs:
        y = largest_distance(tr) if kind == "distance" else mean_reduced_volume(tr)
        t_d = cycle_time(tr)
        if per_cycle and not t_d:
            sys.exit(f"activesurf-plot aggregate: {path}: no growth.cycle_time in its configuration for --per-cycle")
        ax.plot(tr.time / t_d if per_cycle else tr.time, y, label=label(path, tr))
        n = cell_counts(tr)
        print(f"{path}: {tr.frames} frames to t = {tr.time[-1]:g}, cells {n[0]} -> {n[-1]}; "
              f"{'largest distance' if kind == 'distance' else 'mean reduced volume'} {y[0]:.4g} -> {y[-1]:.4g}")
    ax.set_xlabel("time / t_D" if per_cycle else "time [tau]")
    ax.set_ylabel("largest centre distance [ell]" if kind == "distance" else "mean reduced volume <v>")
    ax.legend()
    fig.tight_layout()
    return save_and_report(fig, png)


def plot_snapshots(path, tr, times, colour_by, png):
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(3.2 * len(times), 3.4))
    for k, t in enumerate(times):
        ax = fig.add_subplot(1, len(times), k + 1, projection="3d")
        frame = frame_near(tr, t)
        used = plot_snapshot(ax, tr, frame, colour_by)
        print(f"{path}: frame {frame} (t = {tr.time[frame]:g}): cells {sorted(used)}")
    fig.tight_layout()
    return save_and_report(fig, png)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="activesurf-plot aggregate", description=__doc__.splitlines()[0])
    parser.add_argument("figure", choices=["distance", "volume", "snapshots"])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--times", type=float, nargs="+", help="snapshot times [tau] (default: first, middle, last)")
    # By id: in a synchronous aggregate every living cell has the same generation.
    parser.add_argument("--colour", choices=["generation", "id"], default="id")
    parser.add_argument("--per-cycle", action="store_true", help="time in cycles, t / t_D (to compare growth rates)")
    parser.add_argument("--png")
    args = parser.parse_args(argv)
    runs = [(path, open_or_exit("aggregate", path, Trajectory)) for path in args.runs]
    import matplotlib

    matplotlib.use("Agg")
    png = args.png or f"aggregate_{args.figure}.png"
    if args.figure == "snapshots":
        if len(runs) != 1:
            sys.exit("activesurf-plot aggregate: snapshots takes one run")
        path, tr = runs[0]
        times = args.times or [tr.time[0], tr.time[tr.frames // 2], tr.time[-1]]
        plot_snapshots(path, tr, times, args.colour, png)
    else:
        plot_series(args.figure, runs, png, args.per_cycle)
    print(f"wrote {png}")
    return 0
