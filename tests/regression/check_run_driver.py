#!/usr/bin/env python3
"""activesurf-run from the outside: clear one-line errors and exit != 0 on bad input; a run
killed mid-way leaves a trajectory h5py opens with every completed frame; the XDMF sidecar
parses and references datasets and slabs that exist.

Usage: check_run_driver.py DRIVER POSTPROC_DIR
"""
import os
import signal
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import report  # noqa: E402
import time
import xml.etree.ElementTree as ET

GOOD = """time: {end: 2.0, output_interval: 0.25}
integrator: {method: ida}
cells:
  - {semi_axes: [1.3, 0.877, 0.877], level: 1, tension: 1.0, viscosity: 1.0, friction: 0.3}
"""

BAD = [
    ("time: {end: 2.0, output_interval: 0.25\n", "malformed YAML at line"),
    (GOOD + "colour: red\n", "colour: unknown key"),
    (GOOD.replace("tension: 1.0", "tensoin: 1.0"), "cells[0].tension: required value is missing (found 'cells[0].tensoin': misspelt?)"),
    (GOOD.replace("end: 2.0", "end: -1.0"), "time.end: must be >= 0"),
    (GOOD.replace("viscosity: 1.0", "viscosity: 0"), "cells[0].viscosity: must be positive"),
    (GOOD.replace("method: ida", "method: rk4"), "integrator.method: must be 'ida' or 'euler'"),
    (GOOD.replace("level: 1", "level: two"), "cells[0].level: expected an integer"),
    (GOOD.replace("output_interval: 0.25", "output_interval: 0"), "time.output_interval: must be positive"),
    (GOOD + "adhesion: {depth: 1.0}\n", "adhesion.width: required value is missing"),
    (GOOD + "adhesion: {depth: 1.0, width: 0.1, skin: 0}\n", "adhesion.skin: must be positive"),
    (GOOD + "adhesion: {depth: -1.0, width: 0.1}\n", "adhesion.depth: must be >= 0"),
    (GOOD + "adhesion: {depth: 1.0, width: 0.1, quadrature_subdivisions: 5}\n", "adhesion.quadrature_subdivisions: must be 0, 1, 2 or 3"),
]

OVERLAPPING = """time: {end: 1.0, output_interval: 0.25}
integrator: {method: ida}
adhesion: {depth: 1.0, width: 0.1}
cells:
  - {center: [0, 0, 0], radius: 1.0, level: 1, tension: 1.0, viscosity: 1.0, friction: 0.3}
  - {center: [1.5, 0, 0], radius: 1.0, level: 1, tension: 1.0, viscosity: 1.0, friction: 0.3}
"""


def run(driver, args, timeout=120):
    return subprocess.run([driver] + args, capture_output=True, text=True, timeout=timeout)


def main():
    driver, postproc = sys.argv[1], sys.argv[2]
    sys.path.insert(0, postproc)
    from activesurf.trajectory import Trajectory

    checks = {}
    with tempfile.TemporaryDirectory() as tmp:
        for i, (text, expected) in enumerate(BAD):
            path = os.path.join(tmp, f"bad{i}.yaml")
            with open(path, "w") as f:
                f.write(text)
            r = run(driver, [path, "--output", os.path.join(tmp, "x.h5")])
            lines = r.stderr.strip().splitlines()
            checks[f"bad input: {expected}"] = r.returncode != 0 and len(lines) == 1 and expected in lines[0]

        good = os.path.join(tmp, "good.yaml")
        with open(good, "w") as f:
            f.write(GOOD)
        r = run(driver, [good, "--set", "time.end=0.5", "--set", "cells.0.tensoin=2", "--output", os.path.join(tmp, "y.h5")])
        checks["--set with a misspelt key is an unknown key"] = r.returncode != 0 and "cells[0].tensoin: unknown key" in r.stderr
        r = run(driver, [good, "--restart", os.path.join(tmp, "missing.h5"), "--output", os.path.join(tmp, "y.h5")])
        checks["missing restart file"] = r.returncode != 0 and "missing.h5: cannot open as an HDF5 file" in r.stderr
        notes = os.path.join(tmp, "notes.h5")
        with open(notes, "w") as f:
            f.write("not hdf5")
        r = run(driver, [good, "--restart", notes, "--output", os.path.join(tmp, "y.h5")])
        checks["unreadable restart file"] = r.returncode != 0 and "notes.h5: cannot open as an HDF5 file" in r.stderr

        # A complete short run: output and sidecar.
        out = os.path.join(tmp, "run.h5")
        r = run(driver, [good, "--set", "time.end=0.5", "--output", out])
        checks["short run succeeds"] = r.returncode == 0 and "reached t_end" in r.stdout
        tr = Trajectory(out)
        checks["frames at 0, 0.25, 0.5"] = list(tr.time) == [0.0, 0.25, 0.5]
        checks["--set reached the run"] = "end: 0.5" in tr.configuration
        xdmf = os.path.join(tmp, "run.xdmf")
        root = ET.parse(xdmf).getroot()
        import h5py

        ok = True
        with h5py.File(out, "r") as f:
            grids = root.findall(".//Grid[@GridType='Uniform']")
            ok &= len(grids) == tr.frames * len(tr.cells)
            for item in root.iter("DataItem"):
                if item.get("Format") == "HDF":
                    fname, dset = item.text.strip().split(":")
                    ok &= fname == "run.h5" and dset in f
                    dims = [int(d) for d in item.get("Dimensions").split()]
                    ok &= tuple(dims) == f[dset].shape
        checks["XDMF parses and references existing datasets"] = ok

        # Stop at equilibrium: the spheroid's vertex speeds fall below the tolerance early.
        eq = os.path.join(tmp, "eq.h5")
        r = run(driver, [good, "--set", "time.end=50", "--set", "time.equilibrium_speed=1.0e-3", "--output", eq])
        t_last = Trajectory(eq).time[-1] if r.returncode == 0 else 1e9
        checks["equilibrium stop before t_end"] = r.returncode == 0 and "equilibrium at t" in r.stdout and t_last < 50
        if r.returncode == 0:
            v = Trajectory(eq).cells[0]["velocities"][-1]
            checks["at equilibrium every vertex is slower than the tolerance"] = abs(v).max() < 1.0e-3

        # Cells placed through each other: refused with the intersection guard's exit code 4.
        overlap = os.path.join(tmp, "overlap.yaml")
        with open(overlap, "w") as f:
            f.write(OVERLAPPING)
        r = run(driver, [overlap, "--output", os.path.join(tmp, "o.h5")])
        checks["overlapping cells: exit 4 naming the intersection"] = (
            r.returncode == 4 and "initial surfaces intersect (cell 0 element" in r.stdout)

        # Adhesion far past the buckling threshold (D~ = 1) on a level-1 mesh: the surfaces
        # fold through themselves; the run stops with exit 4 at that frame, which is saved.
        folded = os.path.join(tmp, "folded.h5")
        r = run(driver, [os.path.join(os.path.dirname(postproc), "yaml", "doublet.yaml"), "--output", folded,
                         "--set", "cells.0.level=1", "--set", "cells.1.level=1", "--set", "adhesion.depth=33.3",
                         "--set", "time.end=2", "--set", "time.output_interval=0.05"])
        stopped_at = r.stdout.split("intersect at t = ")[1].split()[0] if "intersect at t = " in r.stdout else "nan"
        saved = Trajectory(folded) if os.path.exists(folded) else None
        checks["intersection mid-run: exit 4, the frame saved"] = (
            r.returncode == 4 and saved is not None and abs(saved.time[-1] - float(stopped_at)) < 1e-9
            and saved.time[-1] < 2)

        # A potential narrower than the interaction points' spacing is run, with a warning.
        r = run(driver, [os.path.join(os.path.dirname(postproc), "yaml", "doublet.yaml"), "--output",
                         os.path.join(tmp, "narrow.h5"), "--set", "adhesion.width=0.04", "--set", "time.end=0.001"])
        checks["under-resolved potential: warned, run"] = (
            r.returncode == 0 and "warning: cell 0: its interaction points lie ~0.0572 apart" in r.stderr)

        # Restart from a mismatched mesh.
        r = run(driver, [good, "--set", "cells.0.level=2", "--restart", out, "--output", os.path.join(tmp, "z.h5")])
        checks["restart with another mesh is refused"] = r.returncode != 0 and "vertices in the restart file" in r.stderr

        # Kill a longer run after a few frames: every completed frame stays readable.
        killed = os.path.join(tmp, "killed.h5")
        p = subprocess.Popen([driver, good, "--set", "time.end=1000", "--set", "time.output_interval=0.05",
                              "--set", "cells.0.level=2", "--output", killed],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.time() + 60
        frames = 0
        while time.time() < deadline and frames < 4:
            time.sleep(0.2)
            try:
                frames = Trajectory(killed).frames
            except Exception:
                frames = 0
        p.send_signal(signal.SIGKILL)
        p.wait()
        tr = Trajectory(killed)
        checks["killed run: file opens with its frames"] = tr.frames >= 4 and tr.cells[0]["positions"].shape[0] == tr.frames
        checks["killed run: frames are finite and ordered"] = (
            bool((tr.time[1:] > tr.time[:-1]).all()) and bool(abs(tr.cells[0]["positions"]).max() < 10))

    return report(checks)


if __name__ == "__main__":
    sys.exit(main())
