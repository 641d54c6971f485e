"""Work-precision figure of activesurf-workprecision output: error against cost for IDA
(adaptive BDF) and the semi-implicit Euler reference."""
import argparse

import h5py
import numpy as np

from activesurf.figures import save_and_report

COLUMNS = ["method", "parameter", "final_error", "trajectory_error", "pressure_error", "wall_seconds",
           "steps", "residual_evaluations", "jacobian_evaluations", "factorisations"]


def read_work_precision(path):
    """Dict of method name ('ida', 'euler') -> dict of column -> array."""
    with h5py.File(path, "r") as f:
        if "work_precision" not in f:
            raise ValueError(f"{path}: no /work_precision table; is this an activesurf-workprecision file?")
        table = np.asarray(f["work_precision"])
    if table.ndim != 2 or table.shape[1] != len(COLUMNS):
        raise ValueError(f"{path}: /work_precision must have {len(COLUMNS)} columns")
    out = {}
    for code, name in ((0, "ida"), (1, "euler")):
        rows = table[table[:, 0] == code]
        out[name] = {c: rows[:, k] for k, c in enumerate(COLUMNS)}
    return out


def plot_work_precision(study, png, error="trajectory_error"):
    """Error against wall time (left) and factorisations (right) per method; writes a PNG and
    returns the drawn lines (activesurf.figures)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(9, 4))
    for name, style in (("ida", "o-"), ("euler", "s--")):
        s = study[name]
        if len(s[error]) == 0:
            continue
        axes[0].loglog(s["wall_seconds"], s[error], style, label=name)
        axes[1].loglog(s["factorisations"], s[error], style, label=name)
    axes[0].set_xlabel("wall time [s]")
    axes[1].set_xlabel("Jacobian factorisations")
    for ax in axes:
        ax.set_ylabel(error.replace("_", " "))
        ax.legend()
    fig.tight_layout()
    return save_and_report(fig, png)


def main(argv=None):
    p = argparse.ArgumentParser(prog="activesurf-plot work-precision", description=__doc__.splitlines()[0])
    p.add_argument("file")
    p.add_argument("--png", default="work_precision.png")
    args = p.parse_args(argv)
    plot_work_precision(read_work_precision(args.file), args.png)
    print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
