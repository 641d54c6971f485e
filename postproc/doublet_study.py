"""Doublet parameter studies (paper Fig. 4C, 4F, 4H and S2 Fig. B): runs activesurf-run on
yaml/doublet.yaml or yaml/asymmetric_doublet.yaml with --set overrides, one run per point
(reused when its file exists), and plots the final states.

  adhesion     contact fraction and pressure vs D~ for several (l~, kappa~, level), with the
               spherical-cap theory (beta from zeta of Eq. 37) beside them (--fine: level 4 too)
  asymmetry    centre positions X_1, X_2 vs alpha = (g1 - g2) / (g1 + g2) at fixed D~
  convergence  Fig. 4F from a sweep folder (--sweep DIR, yaml/sweeps/doublet_convergence.yaml):
               pressure error vs mesh size h against the finest level and against the limit
               fitted without a reference, per D~
  gap          Fig. 4E from a sweep folder (--sweep DIR, yaml/sweeps/doublet_gap.yaml): the
               patch separation d and the centre distance per (l~, kappa~), beside the flat
               patch's d at the run's pressure, d* = r_min - l ln 2, and the cap theory's
               centre distance with that d

Usage: /usr/bin/python3 postproc/doublet_study.py STUDY [--driver build/drivers/activesurf-run]
       [--dir study_runs] [--jobs 2] [--png FILE] [--quick] [--fine] [--equilibrium-speed 1e-4]
       [--sweep DIR]
Each run's file is DIR/<study>_<parameters>.h5; the table is printed and written as CSV.
"""
import argparse
import concurrent.futures
import csv
import os
import subprocess
import sys

import numpy as np
import yaml

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
from activesurf.convergence import extrapolated_fit, observed_orders  # noqa: E402
from activesurf.doublet import Doublet  # noqa: E402
from activesurf.doublet_theory import beta, doublet_centre_distance, doublet_equilibrium, patch_gap  # noqa: E402

ROOT = os.path.dirname(here)


def overrides(d_tilde, width, kappa, level, alpha=0.0, subdivisions=0):
    """--set arguments for a doublet with gamma_bar = 1 and r_min = 3 l; the cells start a
    gap of 2 r_min / 3 + l apart (within the cut-off r_min + 3 l, not touching)."""
    r_min = 3 * width
    gap = r_min + width
    sets = {
        "adhesion.depth": d_tilde / (r_min * width),
        "adhesion.width": width,
        "adhesion.r_min": r_min,
        "adhesion.skin": width,
        "adhesion.quadrature_subdivisions": subdivisions,
        "cells.0.center": f"[{-(1 + gap / 2)},0,0]",
        "cells.1.center": f"[{1 + gap / 2},0,0]",
        "cells.0.tension": 1 + alpha,
        "cells.1.tension": 1 - alpha,
    }
    for c in (0, 1):
        sets[f"cells.{c}.level"] = level
        sets[f"cells.{c}.bending_modulus"] = kappa
    return [a for k, v in sets.items() for a in ("--set", f"{k}={v}")]


def run_point(driver, scenario, path, sets, equilibrium_speed):
    if os.path.exists(path):
        return path, "reused"
    sets = sets + ["--set", f"time.equilibrium_speed={equilibrium_speed}"]
    r = subprocess.run([driver, os.path.join(ROOT, scenario), "--output", path] + sets, capture_output=True, text=True)
    status = (r.stdout.strip().splitlines() or [r.stderr.strip()])[0]
    if r.returncode not in (0, 4):  # 4: stopped at an intersection, the frame is kept
        raise RuntimeError(f"{path}: activesurf-run failed ({r.returncode}): {r.stderr.strip()}")
    return path, status


def run_all(args, points):
    """points: list of (name, scenario, sets, parameters); returns rows with the final state."""
    os.makedirs(args.dir, exist_ok=True)
    rows = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = {pool.submit(run_point, args.driver, sc, os.path.join(args.dir, name + ".h5"), sets,
                               args.equilibrium_speed): params
                   for name, sc, sets, params in points}
        for fut in concurrent.futures.as_completed(futures):
            path, status = fut.result()
            f = Doublet(path).final()
            row = dict(futures[fut], **{k: f[k] for k in ("time", "contact_fraction", "centre_distance")})
            row["pressure"], row["pressure_2"] = f["pressure"]
            row["x_1"], row["x_2"] = f["centres_x"]
            row["status"] = status
            rows.append(row)
            print(f"{os.path.basename(path)}: {status}")
    return rows


def write_table(rows, path):
    keys = list(dict.fromkeys(k for r in rows for k in r))
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, keys, restval="")
        w.writeheader()
        w.writerows(rows)
    for r in rows:
        print("  ".join(f"{k}={v:.5g}" if isinstance(v, float) else f"{k}={v}" for k, v in r.items() if k != "status"))
    print(f"wrote {path}")


def study_adhesion(args):
    # (l~, kappa~, level, interaction subdivisions): the interaction points must lie closer
    # than l (level 2: ~0.06 apart, level 3 with one subdivision: ~0.014).
    sets = [(0.1, 1e-2, 2, 0), (0.02, 1e-2, 3, 1)]
    if not args.quick:
        sets += [(0.1, 1e-1, 2, 0), (0.05, 1e-2, 3, 0)]
    if args.fine:  # the paper's narrow potential resolved by the mechanics mesh itself
        sets += [(0.02, 1e-2, 4, 0)]
    d_values = [0.05, 0.1, 0.15]
    points = [(f"adhesion_l{w}_k{k}_L{L}_s{sub}_D{D}", "yaml/doublet.yaml", overrides(D, w, k, L, subdivisions=sub),
               {"d_tilde": D, "width": w, "kappa": k, "level": L}) for (w, k, L, sub) in sets for D in d_values]
    sets = [s[:3] for s in sets]
    rows = sorted(run_all(args, points), key=lambda r: (r["width"], r["kappa"], r["level"], r["d_tilde"]))
    b = beta(3.0)
    for r in rows:
        r["cap_theory"] = doublet_equilibrium(r["d_tilde"], b)["contact_fraction"]
        r["cap_pressure"] = doublet_equilibrium(r["d_tilde"], b)["pressure"]
    write_table(rows, os.path.splitext(args.png)[0] + ".csv")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    D = np.linspace(0, 2 / b, 100)
    th = [doublet_equilibrium(x, b) for x in D]
    ax[0].plot(D, [t["contact_fraction"] for t in th], "k:", label="spherical caps")
    ax[1].plot(D, [t["pressure"] for t in th], "k:", label="spherical caps")
    for (w, k, L) in sets:
        sel = [r for r in rows if (r["width"], r["kappa"], r["level"]) == (w, k, L)]
        lab = f"l~={w}, kappa~={k}, level {L}"
        ax[0].plot([r["d_tilde"] for r in sel], [r["contact_fraction"] for r in sel], "o-", label=lab)
        ax[1].plot([r["d_tilde"] for r in sel], [r["pressure"] for r in sel], "o-", label=lab)
    for a in ax:
        a.axvline(2 / b, c="grey", lw=0.8)
        a.set_xlabel("D~ = D r_min l / gamma_bar")
        a.legend(fontsize=8)
    ax[0].set_ylabel("A_contact / A")
    ax[1].set_ylabel("P [gamma_bar / ell]")
    fig.tight_layout()
    fig.savefig(args.png, dpi=120)
    print(f"wrote {args.png}")


def study_asymmetry(args):
    alphas = [0.0, 0.2, 0.4] if args.quick else [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6]
    points = [(f"asymmetry_a{a}", "yaml/asymmetric_doublet.yaml", overrides(0.072, 0.1, 1e-2, 2, a), {"alpha": a})
              for a in alphas]
    rows = sorted(run_all(args, points), key=lambda r: r["alpha"])
    write_table(rows, os.path.splitext(args.png)[0] + ".csv")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5, 4))
    ax.plot([r["alpha"] for r in rows], [r["x_1"] for r in rows], "o-", label="X_1 (tension 1 + alpha)")
    ax.plot([r["alpha"] for r in rows], [r["x_2"] for r in rows], "s-", label="X_2 (tension 1 - alpha)")
    ax.set_xlabel("alpha = (g1 - g2) / (g1 + g2)")
    ax.set_ylabel("centre x [ell]")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.png, dpi=120)
    print(f"wrote {args.png}")


def read_summary(args, study, sweep_file, needed):
    """The rows of DIR/summary.csv of the study's sweep, refusing a folder without the columns."""
    if not args.sweep:
        sys.exit(f"doublet_study {study}: --sweep DIR, the output folder of activesurf-sweep {sweep_file}")
    summary = os.path.join(args.sweep, "summary.csv")
    try:
        with open(summary) as f:
            runs = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"doublet_study {study}: {summary}: {e.strerror}")
    missing = set(needed) - set(runs[0] if runs else {})
    if missing:
        sys.exit(f"doublet_study {study}: {summary}: no column {', '.join(sorted(missing))} (observables of the sweep)")
    return runs


def study_gap(args):
    """Fig. 4E from the folder of `activesurf-sweep yaml/sweeps/doublet_gap.yaml`: the patch
    separation along the line of centres against the flat patch's at the run's pressure."""
    runs = read_summary(args, "gap", "yaml/sweeps/doublet_gap.yaml",
                        {"contact_gap", "pressure", "largest_centre_distance", "contact_fraction"})
    rows = []
    for r in runs:
        if r["exit"] != "0" or not r["contact_gap"]:
            print(f"{r['name']}: left out (exit {r['exit']} {r['message']})")
            continue
        d = Doublet(os.path.join(args.sweep, r["name"] + ".h5"))
        kappa = float(yaml.safe_load(d.trajectory.configuration)["cells"][0]["bending_modulus"])
        P, gap = float(r["pressure"]), float(r["contact_gap"])
        flat = patch_gap(P, d.depth, d.width, d.r_min)
        rows.append({"run": r["name"], "l_tilde": d.width, "kappa": kappa, "d_tilde": d.d_tilde, "time": float(r["time"]),
                     "gap": gap, "flat_patch_gap": flat, "gap_over_flat": gap / flat,
                     "d_star": d.r_min - d.width * np.log(2), "centre_distance": float(r["largest_centre_distance"]),
                     # The caps of the kappa~ -> 0 theory with the flat patch's gap between them.
                     "cap_centre_distance": doublet_centre_distance(d.d_tilde, beta(d.r_min / d.width), flat),
                     "contact_fraction": float(r["contact_fraction"]), "pressure": P})
    if not rows:
        sys.exit(f"doublet_study gap: {args.sweep}: no run ended")
    write_table(rows, os.path.splitext(args.png)[0] + ".csv")


def study_convergence(args):
    """Fig. 4F from the folder of `activesurf-sweep yaml/sweeps/doublet_convergence.yaml`: per
    D~, each level's pressure error against the finest level and against the limit fitted
    without a reference (P = P* + C h^p); per h, the spread over D~ (the paper's box plot)."""
    runs = read_summary(args, "convergence", "yaml/sweeps/doublet_convergence.yaml",
                        {"pressure", "edge_length", "pressure_rate"})
    by_d = {}
    for r in runs:
        if r["exit"] != "0" or not r["pressure"]:
            print(f"{r['name']}: left out (exit {r['exit']} {r['message']})")
            continue
        d = round(Doublet(os.path.join(args.sweep, r["name"] + ".h5")).d_tilde, 6)
        by_d.setdefault(d, []).append({"d_tilde": d, "run": r["name"], "mesh": r.get("point", ""), "time": float(r["time"]),
                                       "h": float(r["edge_length"]), "pressure": float(r["pressure"]),
                                       "pressure_rate": float(r["pressure_rate"])})
    rows = []
    for d, sel in sorted(by_d.items()):
        sel.sort(key=lambda r: -r["h"])
        reference = sel[-1]["pressure"]
        for r in sel[:-1]:
            r["error_vs_finest"] = abs(r["pressure"] - reference) / reference
        if len(sel) >= 3:
            p, limit, _ = extrapolated_fit([r["h"] for r in sel], [r["pressure"] for r in sel])
            for r in sel:
                r["fitted_order"], r["fitted_limit"] = p, limit
                r["error_vs_limit"] = abs(r["pressure"] - limit) / limit
            orders = observed_orders([r["h"] for r in sel[:-1]], [r["error_vs_finest"] for r in sel[:-1]])
            for r, q in zip(sel[1:-1], orders):
                r["order_vs_finest"] = q
        rows += sel
    if not rows:
        sys.exit(f"doublet_study convergence: {args.sweep}: no run ended")
    write_table(rows, os.path.splitext(args.png)[0] + ".csv")
    # The box plot: per mesh (the sweep's point), the spread of the error over D~.
    for mesh in dict.fromkeys(r["mesh"] for r in rows if "error_vs_finest" in r):
        sel = [r for r in rows if r["mesh"] == mesh and "error_vs_finest" in r]
        e = [r["error_vs_finest"] for r in sel]
        print(f"{mesh}: h = {np.mean([r['h'] for r in sel]):.4f}, error vs finest over D~: median {np.median(e):.3g}, "
              f"min {min(e):.3g}, max {max(e):.3g}")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5, 4))
    for d, sel in sorted(by_d.items()):
        sel = [r for r in sel if "error_vs_finest" in r]
        ax.loglog([r["h"] for r in sel], [r["error_vs_finest"] for r in sel], "o-", label=f"D~={d:g}")
    errors = [r for r in rows if "error_vs_finest" in r]
    if errors:
        h = np.array(sorted({r["h"] for r in errors}, reverse=True))
        ax.loglog(h, (h / h[0]) ** 3 * max(r["error_vs_finest"] for r in errors), "k--", label="h^3")
    ax.set_xlabel("h / ell (control edge length)")
    ax.set_ylabel("|P - P(finest)| / P")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.png, dpi=120)
    print(f"wrote {args.png}")


def main():
    studies = {"adhesion": study_adhesion, "asymmetry": study_asymmetry, "convergence": study_convergence,
               "gap": study_gap}
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("study", choices=sorted(studies))
    p.add_argument("--driver", default=os.path.join(ROOT, "build", "drivers", "activesurf-run"))
    p.add_argument("--dir", default="study_runs")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--png", default=None)
    p.add_argument("--quick", action="store_true", help="fewer, coarser points")
    p.add_argument("--fine", action="store_true", help="adhesion: add l~ = 0.02 at level 4 (minutes per point)")
    p.add_argument("--sweep", help="convergence, gap: the output folder of its sweep")
    p.add_argument("--equilibrium-speed", type=float, default=1e-4,
                   help="stop a run once the shape moves slower (normal speed of the limit surfaces, rigid "
                        "motions removed; tangential creep does not count)")
    args = p.parse_args()
    args.png = args.png or f"doublet_{args.study}.png"
    if args.study not in ("convergence", "gap") and not os.access(args.driver, os.X_OK):
        sys.exit(f"doublet_study: {args.driver}: not an executable (build first, or pass --driver)")
    studies[args.study](args)


if __name__ == "__main__":
    main()
