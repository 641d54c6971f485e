"""activesurf-plot: the figures of activesurf runs, one subcommand each.

  doublet        contact fraction and pressure of a doublet vs time, with the cap theory
  sheet          the epithelial sheet's volume, areas and polarity against D~
  aggregate      a growing aggregate: largest centre distance, mean reduced volume, snapshots
  snapshot       a 3D picture of one frame of any trajectory (cells coloured, optional field)
  series         the summary's observables at every frame of one or more runs (table, CSV, plot)
  sphere-flow    the sphere-flow study's errors against the mesh size (activesurf-flow output)
  work-precision the work-precision study (activesurf-workprecision output)

Usage: activesurf-plot COMMAND ARGS...   (activesurf-plot COMMAND --help for its arguments)
Also as `python3 -m activesurf COMMAND ...` with postproc/ on PYTHONPATH, without installing.
"""
import importlib
import sys

COMMANDS = {
    "doublet": "activesurf.commands.doublet",
    "sheet": "activesurf.commands.sheet",
    "aggregate": "activesurf.commands.aggregate",
    "snapshot": "activesurf.commands.snapshot",
    "series": "activesurf.commands.series",
    "sphere-flow": "activesurf.sphere_flow",
    "work-precision": "activesurf.work_precision",
}


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    if not argv or argv[0] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if argv else 2
    name, rest = argv[0], argv[1:]
    if name not in COMMANDS:
        print(f"activesurf-plot: unknown command '{name}' (one of: {', '.join(COMMANDS)})", file=sys.stderr)
        return 2
    code = importlib.import_module(COMMANDS[name]).main(rest)
    return 0 if code is None else int(code)
