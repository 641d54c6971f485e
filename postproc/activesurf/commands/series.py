"""Observables of every frame of one or more runs, as time series: a table on stdout (one row
per frame: run, frame, time, the observables), optionally as CSV and as a plot against time.
The names are those of activesurf-sweep's summary (activesurf/observables.py), NAME:ID for
one cell's value of a per-cell one; time is always the third column. A frame where an
observable is undefined (no contact yet, no frame before it) gets an empty CSV field and 'nan'
in the table; one undefined in every frame of every run is named on stderr with the reason.

For a run continued with --restart into another file, --origin names its first file, whose
frame 0 gives r0 (largest_centre_distance) and the sheet's lattice.

Usage: activesurf-plot series NAME[,NAME...] RUN.h5 [RUN.h5 ...] [--every K] [--origin FIRST.h5]
                              [--csv FILE] [--png FILE]
"""
import argparse
import csv
import math
import os
import sys

from activesurf import observables
from activesurf.commands import open_or_exit
from activesurf.figures import save_and_report
from activesurf.trajectory import Trajectory


def series(tr, names, every=1, origin=None, reasons=None):
    """[(frame, {name: value or None})] over frames 0, every, 2 every, ... and always the last;
    `origin`: the trajectory whose frame 0 is the run's start (default `tr`); `reasons`, a
    dict, gets each undefined name's first reason."""
    frames = list(range(0, tr.frames, every))
    if frames[-1] != tr.frames - 1:
        frames.append(tr.frames - 1)
    rows = []
    for f in frames:
        values = {}
        for name in names:
            try:
                values[name] = observables.at_frame(tr, [name], f, origin)[name]
            except ValueError as why:  # undefined in this frame (e.g. no contact region yet)
                values[name] = None
                if reasons is not None:
                    reasons.setdefault(name, str(why))
        rows.append((f, values))
    return rows


def main(argv=None):
    parser = argparse.ArgumentParser(prog="activesurf-plot series", description=__doc__.splitlines()[0])
    parser.add_argument("names", help="observables, comma-separated (e.g. contact_roughness,pressure:1)")
    parser.add_argument("runs", nargs="+", help="trajectories (.h5)")
    parser.add_argument("--every", type=int, default=1, help="every K-th frame (and the last); default 1")
    parser.add_argument("--origin", help="the first file of a run continued with --restart (its frame 0 is the start)")
    parser.add_argument("--csv", help="also write the table as CSV")
    parser.add_argument("--png", help="also plot each observable against time")
    args = parser.parse_args(argv)
    names = [n for n in args.names.split(",") if n and n != "time"]  # time: a column anyway
    for name in names:
        if (why := observables.check_name(name)) is not None:
            sys.exit(f"activesurf-plot series: {why}")
    if not names and "time" not in args.names.split(","):
        sys.exit("activesurf-plot series: no observable named")
    if args.every < 1:
        sys.exit(f"activesurf-plot series: --every must be >= 1, not {args.every}")

    origin = open_or_exit("series", args.origin, Trajectory) if args.origin else None
    table = []  # (run, frame, time, {name: value})
    reasons = {}
    for path in args.runs:
        tr = open_or_exit("series", path, Trajectory)
        table += [(path, f, float(tr.time[f]), v) for f, v in series(tr, names, args.every, origin, reasons)]
    for name in names:
        if all(v[name] is None for *_, v in table):
            print(f"activesurf-plot series: {name} is undefined in every frame: {reasons[name]}", file=sys.stderr)

    print(f"{'run':<30} {'frame':>5} {'time':>10} " + " ".join(f"{n:>16}" for n in names))
    for path, f, t, v in table:
        cells = " ".join(f"{(math.nan if v[n] is None else v[n]):>16.6g}" for n in names)
        print(f"{os.path.basename(path):<30} {f:>5} {t:>10.5g} {cells}")
    if args.csv:
        with open(args.csv, "w", newline="") as out:
            w = csv.writer(out)
            w.writerow(["run", "frame", "time"] + names)
            for path, f, t, v in table:
                w.writerow([path, f, repr(t)] + ["" if v[n] is None else repr(v[n]) for n in names])
        print(f"wrote {args.csv}")
    if args.png:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(len(names), 1, figsize=(6, 2.6 * len(names)), squeeze=False)
        for ax, name in zip(axes[:, 0], names):
            for path in args.runs:
                points = [(t, v[name]) for p, _, t, v in table if p == path and v[name] is not None]
                if points:
                    ax.plot(*zip(*points), label=os.path.basename(path))
            ax.set_ylabel(name)
            ax.set_xlabel("time [tau]")
            ax.legend(fontsize="small")
        fig.tight_layout()
        save_and_report(fig, args.png)
        print(f"wrote {args.png}")
    return 0
