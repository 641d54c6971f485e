"""One doublet run against the spherical-cap theory: contact fraction and pressure over time
(paper Fig. 4A) with the theory's equilibrium values as dashed lines.

Usage: activesurf-plot doublet RUN.h5 [--png FILE]
"""
import argparse

from activesurf.doublet import Doublet
from activesurf.doublet_theory import beta, doublet_equilibrium
from activesurf.commands import open_or_exit
from activesurf.figures import save_and_report


def main(argv=None):
    parser = argparse.ArgumentParser(prog="activesurf-plot doublet", description=__doc__.splitlines()[0])
    parser.add_argument("run")
    parser.add_argument("--png", default="doublet.png")
    args = parser.parse_args(argv)
    d = open_or_exit("doublet", args.run, Doublet)
    # The cap theory is for two equal tensions only.
    theory = doublet_equilibrium(d.d_tilde, beta(d.r_min / d.width), d.gamma_bar) if d.alpha == 0 else None
    f = d.final()
    print(f"D~ = {d.d_tilde:.4g}, l~ = {d.width:.3g}, alpha = {d.alpha:.3g}: at t = {f['time']:.3g} contact "
          f"fraction {f['contact_fraction']:.4f}, pressures {f['pressure'][0]:.5f} / {f['pressure'][1]:.5f}, "
          f"centre distance {f['centre_distance']:.4f}")
    if theory:
        print(f"spherical-cap theory: contact fraction {theory['contact_fraction']:.4f}, pressure {theory['pressure']:.5f}")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 2, figsize=(9, 3.6))
    for c in range(2):
        ax[0].plot(d.time, d.contact_fraction[c], label=f"cell {c}")
        ax[1].plot(d.time, d.pressure[c], label=f"cell {c}")
    if theory:
        ax[0].axhline(theory["contact_fraction"], ls="--", c="k", label="spherical caps")
        ax[1].axhline(theory["pressure"], ls="--", c="k", label="spherical caps")
    ax[0].set_ylabel("A_contact / A")
    ax[1].set_ylabel("pressure P [gamma_bar / ell]")
    for a in ax:
        a.set_xlabel("time [eta / gamma_bar]")
        a.legend()
    fig.suptitle(f"doublet, D~ = {d.d_tilde:.3g}, l~ = {d.width:.3g}, alpha = {d.alpha:.3g}")
    fig.tight_layout()
    save_and_report(fig, args.png)
    print(f"wrote {args.png}")
    return 0
