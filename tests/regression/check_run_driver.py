#!/usr/bin/env python3
"""activesurf-run from the outside: clear one-line errors and exit != 0 on bad input; a run
killed mid-way leaves a trajectory h5py opens with every completed frame; the XDMF sidecar
parses and references datasets and slabs that exist.

Usage: check_run_driver.py DRIVER POSTPROC_DIR
"""
import os
import resource
import signal
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import SANITIZED, SLOWDOWN, report  # noqa: E402
import time
import xml.etree.ElementTree as ET

import h5py
import numpy as np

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
    (GOOD.replace("level: 1", "level: 1, sphere_fit: exact"),
     "cells[0].sphere_fit: must be limit_points, curvature or equilibrium, got 'exact'"),
    (GOOD.replace("level: 1", "level: 1, sphere_fit: equilibrium"),
     "cells[0].sphere_fit: fits a sphere: give radius (or equal semi_axes), not an ellipsoid"),
    (GOOD.replace("semi_axes: [1.3, 0.877, 0.877], level: 1",
                  "radius: 1, level: 1, sphere_fit: equilibrium, tension_pattern: [{A: 2, a: 0, value: 1}]"),
     "cells[0].sphere_fit: equilibrium needs a uniform tension (a tension_pattern term with A = 0) or bending"),
    (GOOD.replace("output_interval: 0.25", "output_interval: 0.25, equilibrium_rate: -1.0e-4"),
     "time.equilibrium_rate: must be >= 0"),
    (GOOD.replace("method: ida", "method: rk4"), "integrator.method: must be 'ida' or 'euler'"),
    (GOOD.replace("method: ida", "method: ida, distributed_preconditioner: ranks"),
     "integrator.distributed_preconditioner: expected 'rank', 'cells', 'overlap' or 'petsc', got 'ranks'"),
    (GOOD.replace("method: ida", "method: ida, petsc_options: '-pc_type gamg'"),
     "integrator.petsc_options: applies to distributed_preconditioner: petsc only"),
    (GOOD.replace("method: ida", "method: ida, krylov_overlap: 1"),
     "integrator.krylov_overlap: applies to linear_solver: krylov only"),
    (GOOD.replace("method: ida", "method: ida, linear_solver: krylov, krylov_overlap: 4"),
     "integrator.krylov_overlap: must be in [0, 3]"),
    (GOOD.replace("level: 1", "level: two"), "cells[0].level: expected an integer"),
    (GOOD.replace("output_interval: 0.25", "output_interval: 0"), "time.output_interval: must be positive"),
    (GOOD + "adhesion: {depth: 1.0}\n", "adhesion.width: required value is missing"),
    (GOOD + "adhesion: {depth: 1.0, width: 0.1, skin: 0}\n", "adhesion.skin: must be positive"),
    (GOOD + "adhesion: {depth: -1.0, width: 0.1}\n", "adhesion.depth: must be >= 0"),
    (GOOD + "adhesion: {depth: 1.0, width: 0.1, quadrature_subdivisions: 5}\n", "adhesion.quadrature_subdivisions: must be 0, 1, 2 or 3"),
    (GOOD + "adhesion: {depth: 0, width: 0.1, self_repulsion: true}\n", "adhesion.self_repulsion: needs depth > 0"),
    (GOOD + "adhesion: {depth: 1.0, width: 0.1, self_repulsion: 2}\n", "adhesion.self_repulsion: expected"),
    (GOOD.replace("end: 2.0", "end: .inf"), "time.end: expected a finite number, got '.inf'"),
    (GOOD.replace("viscosity: 1.0", "viscosity: inf"), "cells[0].viscosity: expected a number, got 'inf'"),
    (GOOD.replace("[1.3, 0.877, 0.877]", "[1.3, .nan, 0.877]"), "cells[0].semi_axes: expected a finite number, got '.nan'"),
    (GOOD.replace("friction: 0.3", "pressure: \"1abc\""), "cells[0].pressure: expected 'constrained' or a finite number, got '1abc'"),
    (GOOD.replace("friction: 0.3", "friction: 0"), "cells[0].friction: must be positive: without adhesion nothing else fixes"),
    (GOOD.replace("friction: 0.3", "friction: 0.3, tension_pattern: [{A: 2147483647, a: 0, value: 1}]"),
     "cells[0].tension_pattern[0].A: must be in [0, 200], got 2147483647"),
    ("? [a, b]\n: 1\n" + GOOD, "top level: a key must be a plain name, not a list"),
    (GOOD.replace("end: 2.0", "end: *nowhere"), "malformed YAML at line 1"),
    (GOOD + "remeshing: {aspect_ratio: 1.5}\n", "remeshing.aspect_ratio: a remeshed cell's worst triangle"),
    (GOOD + "remeshing: {aspect_ratio: 3, daughters: true}\n", "remeshing.daughters: unknown key"),
    (GOOD + "remeshing: {aspect_ratio: yes}\n", "remeshing.aspect_ratio: expected"),
    (GOOD + "remeshing: {aspect_ratio: 3, method: remesh}\n", "remeshing.method: expected 'icosphere' or 'cgal', got 'remesh'"),
    (GOOD + "growth: {cycle_time: -1}\n", "growth.cycle_time: must be positive, got -1"),
    (GOOD + "growth: {cycle_time: 5, cycle_time_spread: 1}\n", "growth.cycle_time_spread: must be in [0, 1)"),
    (GOOD.replace("friction: 0.3", "friction: 0.3, pressure: 2") + "growth: {cycle_time: 5}\n",
     "cells[0].pressure: growth needs a volume-constrained cell"),
    (GOOD + "growth: {cycle_time: 1, separation: 0.2, division_plane: [0, 0, 0]}\n",
     "growth.division_plane: the normal of the division plane must not be zero"),
    (GOOD + "growth: {cycle_time: 0.1, separation: 0.2, max_cells: 16}\n",
     "growth.max_cells: the divisions up to time.end would make more than 16 cells"),
    (GOOD + "growth: {cycle_time: 1}\n", "growth.divide: cells divide before time.end, which needs adhesion"),
    (GOOD + "adhesion: {depth: 1.0, width: 0.2, r_min: 0.1}\ngrowth: {cycle_time: 1}\n",
     "growth.separation: adhesion r_min - width ln 2 is not positive"),
    (GOOD + "growth: {cycle_time: 1, separation: -0.1}\n", "growth.separation: must be positive"),
    (GOOD + "growth: {cycle_time: 1, separation: 0.2, division_plane: sideways}\n",
     "growth.division_plane: expected random, longest_axis or a normal [x, y, z], got 'sideways'"),
    (GOOD + "growth: {cycle_time: 1, separation: 0.2, divide: maybe}\n", "growth.divide: expected"),
    # Duplicate keys (yaml-cpp would keep the first silently), and keys that are no names.
    (GOOD.replace("tension: 1.0", "tension: 1.0, tension: x"), "cells[0].tension: given twice (lines 4 and 4)"),
    (GOOD + "time: {end: 1.0, output_interval: 0.5}\n", "time: given twice (lines 1 and 5)"),
    (GOOD.replace("method: ida}", "method: ida, method: euler}"), "integrator.method: given twice"),
    ("~: 1\n" + GOOD, "top level: a key must be a plain name, not empty (null, '~')"),
    (GOOD + "x: " + "[" * 3000 + "]" * 3000 + "\n", "levels deep, beyond what the YAML reader accepts"),
    # Relations between keys.
    (GOOD.replace("method: ida", "method: ida, min_step: 0.1, max_step: 0.01"),
     "integrator.min_step: min_step 0.1 is above max_step 0.01"),
    (GOOD.replace("method: ida", "method: ida, relative_tolerance: 1"), "integrator.relative_tolerance: must be in (0, 1)"),
    (GOOD.replace("method: ida", "method: euler, dt: 5"), "integrator.dt: the Euler step 5 is longer than the whole run"),
    (GOOD.replace("method: ida", "method: euler, dt: 1e-9"), "integrator.dt: time.end / dt = 2e+09 Euler steps"),
    (GOOD.replace("output_interval: 0.25", "output_interval: 1e-6"),
     "time.output_interval: time.end / output_interval = 2e+06 frames, more than 100000"),
    # Magnitudes beyond the documented range, which used to end in a solver failure at t = 0.
    (GOOD.replace("viscosity: 1.0", "viscosity: 1e300"), "cells[0].viscosity: '1e300' is beyond the range of any setting"),
    (GOOD.replace("tension: 1.0", "tension: 1e300"), "cells[0].tension: '1e300' is beyond the range"),
    (GOOD.replace("[1.3, 0.877, 0.877]", "[1e300, 0.877, 0.877]"), "cells[0].semi_axes: '1e300' is beyond the range"),
    (GOOD.replace("level: 1,", "level: 1, center: [1e300, 0, 0],"), "cells[0].center: '1e300' is beyond the range"),
    (GOOD.replace("level: 1,", "level: 1, center: [1e7, 0, 0],"), "cells[0].center: more than 1e6 cell radii"),
    (GOOD.replace("viscosity: 1.0", "viscosity: 1e-300"), "cells[0].viscosity: 1e-300 is below the range"),
    (GOOD + "adhesion: {depth: 1e300, width: 0.1}\n", "adhesion.depth: '1e300' is beyond the range"),
    (GOOD + "adhesion: {depth: 1.0, width: 2.0}\n",
     "adhesion.width: the potential reaches r_min + 3 width = 12, more than the smallest cell's diameter 1.754"),
    (GOOD + "adhesion: {depth: 1.0, width: 0.1, skin: 5}\n", "adhesion.skin: the contact skin 5 exceeds"),
    (GOOD + "output: ''\n", "output: a file name must not be empty"),
    (GOOD.replace("tension: 1.0", "tension: 1e4"), "cells[0].tension: 10000 is outside the documented range [0.001, 1000]"),
    (GOOD.replace("friction: 0.3", "friction: 1e-9"), "cells[0].friction: 1e-09 is outside the documented range"),
    (GOOD.replace("[1.3, 0.877, 0.877]", "[1.3, 0.877, 1e-3]"), "cells[0].semi_axes: 0.001 is outside the documented range [0.01, 100]"),
]

# Overrides that yaml-cpp alone would report without the file or the key.
BAD_SETS = [
    ("time.end.x=1", "--set time.end.x: 'end' is a value, not a section"),
    ("time.end=[1", "--set time.end=[1: malformed value: end of sequence flow not found"),
    ("cells.1x.radius=1", "--set cells.1x.radius: '1x' must be a list index"),
    # A section --set creates is validated like any: a misspelt one is an unknown key.
    ("adhesoin.depth=1", "adhesoin: unknown key (did you mean 'adhesion'?)"),
]

OVERLAPPING = """time: {end: 1.0, output_interval: 0.25}
integrator: {method: ida}
adhesion: {depth: 1.0, width: 0.1}
cells:
  - {center: [0, 0, 0], radius: 1.0, level: 1, tension: 1.0, viscosity: 1.0, friction: 0.3}
  - {center: [1.5, 0, 0], radius: 1.0, level: 1, tension: 1.0, viscosity: 1.0, friction: 0.3}
"""




def run(driver, args, timeout=120):
    return subprocess.run([driver] + args, capture_output=True, text=True, timeout=timeout * SLOWDOWN)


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
        for assignment, expected in BAD_SETS:
            r = run(driver, [good, "--set", assignment, "--output", os.path.join(tmp, "x.h5")])
            lines = r.stderr.strip().splitlines()
            checks[f"bad --set: {expected}"] = (
                r.returncode == 1 and len(lines) == 1 and lines[0].startswith(f"activesurf-run: {good}: ")
                and expected in lines[0])
        r = run(driver, [tmp, "--output", os.path.join(tmp, "x.h5")])
        checks["a directory as the scenario"] = r.returncode == 1 and f"{tmp}: is a directory, not a scenario file" in r.stderr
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
        # Not on a terminal: a progress line for every frame after the first, at its time.
        progress = [l for l in r.stdout.splitlines() if l.startswith("frame at t = ")]
        checks["a progress line per frame after the first, at its time, when stdout is not a terminal"] = (
            [float(l.split()[4]) for l in progress] == list(tr.time[1:]) and all(" of 0.5: " in l for l in progress))
        checks["--set reached the run"] = "end: 0.5" in tr.configuration
        # --set can add a section the scenario lacks; its setting then acts (the net moved).
        noisy = os.path.join(tmp, "noisy.h5")
        r = run(driver, [good, "--set", "time.end=0", "--set", "perturbation.amplitude=0.01", "--output", noisy])
        moved = np.abs(Trajectory(noisy).cells[0]["positions"][0] - tr.cells[0]["positions"][0]).max() if r.returncode == 0 else 0
        checks["--set adds a missing section, and it acts"] = (
            r.returncode == 0 and "amplitude: 0.01" in Trajectory(noisy).configuration and moved > 1e-4)
        before = os.path.join(tmp, "before.h5")
        r = run(driver, ["--set", "time.end=0.25", good, "--set", "cells.0.level=2", "--output", before])
        checks["--set before and after the scenario, one value each"] = (
            r.returncode == 0 and Trajectory(before).time[-1] == 0.25
            and Trajectory(before).cells[0]["positions"].shape[1] == 162)
        xdmf = os.path.join(tmp, "run.xdmf")
        root = ET.parse(xdmf).getroot()

        ok = True
        with h5py.File(out, "r") as f:
            grids = root.findall(".//Grid[@GridType='Uniform']")
            ok &= len(grids) == 2 * tr.frames * len(tr.cells)  # limit surface and control mesh
            ok &= {g.get("Name") for g in grids} == {"cell 0", "cell 0 control mesh"}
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
        shown = float(r.stdout.split("shape speed ")[1].split()[0]) if "shape speed " in r.stdout else 1e9
        checks["at equilibrium the shape speed is below the tolerance"] = shown < 1.0e-3
        # A restart from a frame before the stop stops at the same frame, for the same reason.
        eq2 = os.path.join(tmp, "eq2.h5")
        r2 = run(driver, [good, "--set", "time.end=50", "--set", "time.equilibrium_speed=1.0e-3",
                          "--restart", eq + ":2", "--output", eq2])
        checks["restarted run stops at rest at the same time"] = (
            r2.returncode == 0 and "equilibrium at t" in r2.stdout and Trajectory(eq2).time[-1] == t_last
            and abs(Trajectory(eq2).cells[0]["positions"][-1] - Trajectory(eq).cells[0]["positions"][-1]).max() < 1e-5)

        # Stop when the observables are stationary: the rate printed is that of the last two
        # frames of the file (pressure, area, contact area as the reader gives them), below the
        # tolerance, and the frames before were not yet (the run stopped at the first such frame).
        rate_tol = 2.0e-3
        rq = os.path.join(tmp, "rate.h5")
        r = run(driver, [good, "--set", "time.end=50", "--set", f"time.equilibrium_rate={rate_tol}", "--output", rq])
        shown = float(r.stdout.split("observable change ")[1].split()[0]) if "observable change " in r.stdout else 1e9
        if r.returncode == 0 and shown < 1e9:
            tr = Trajectory(rq)

            def fastest_rate(k):  # between frames k - 1 and k, over every cell
                dt = tr.time[k] - tr.time[k - 1]
                rates = []
                for c in tr.cells:
                    p, a, ac = c["pressure"], c["area"], c["contact_area"]
                    scale = max(a[k], a[k - 1])
                    rates += [abs(p[k] - p[k - 1]) / (dt * max(abs(p[k]), abs(p[k - 1]))),
                              abs(a[k] - a[k - 1]) / (dt * scale), abs(ac[k] - ac[k - 1]) / (dt * scale)]
                return max(rates)

            last = tr.frames - 1
            checks["rate stop: the printed rate is the last two frames' fastest relative change"] = (
                tr.time[-1] < 50 and abs(fastest_rate(last) - shown) <= 2e-3 * shown)
            checks["rate stop: below the tolerance, and not yet at the frame before"] = (
                fastest_rate(last) < rate_tol and last >= 2 and fastest_rate(last - 1) >= rate_tol)
            r2 = run(driver, [good, "--set", "time.end=50", "--set", f"time.equilibrium_rate={rate_tol}",
                              "--restart", rq + ":2", "--output", os.path.join(tmp, "rate2.h5")])
            checks["rate stop: a restarted run stops at the same time"] = (
                r2.returncode == 0 and Trajectory(os.path.join(tmp, "rate2.h5")).time[-1] == tr.time[-1])
        else:
            checks["rate stop: the run stops at rest, saying how fast its observables change"] = False

        # Cells placed through each other: refused with the intersection guard's exit code 4.
        overlap = os.path.join(tmp, "overlap.yaml")
        with open(overlap, "w") as f:
            f.write(OVERLAPPING)
        r = run(driver, [overlap, "--output", os.path.join(tmp, "o.h5")])
        checks["overlapping cells: exit 4 naming the intersection"] = (
            r.returncode == 4 and "initial surfaces intersect (cell 0 element" in r.stderr
            and not os.path.exists(os.path.join(tmp, "o.h5")) and "wrote" not in r.stdout)

        # Adhesion far past the buckling threshold (D~ = 1) on a level-1 mesh: the surfaces
        # fold through themselves; the run stops with exit 4 at that frame, which is saved.
        folded = os.path.join(tmp, "folded.h5")
        r = run(driver, [os.path.join(os.path.dirname(postproc), "yaml", "doublet.yaml"), "--output", folded,
                         "--set", "cells.0.level=1", "--set", "cells.1.level=1", "--set", "adhesion.depth=33.3",
                         "--set", "time.end=2", "--set", "time.output_interval=0.05"])
        stopped_at = r.stderr.split("intersect at t = ")[1].split()[0] if "intersect at t = " in r.stderr else "nan"
        saved = Trajectory(folded) if os.path.exists(folded) else None
        checks["intersection mid-run: exit 4, the frame saved"] = (
            r.returncode == 4 and saved is not None and abs(saved.time[-1] - float(stopped_at)) < 1e-9
            and saved.time[-1] < 2)

        # A potential narrower than the interaction points' spacing is run, with a warning.
        r = run(driver, [os.path.join(os.path.dirname(postproc), "yaml", "doublet.yaml"), "--output",
                         os.path.join(tmp, "narrow.h5"), "--set", "adhesion.width=0.04", "--set", "time.end=0.001"])
        checks["under-resolved potential: warned, run"] = (
            r.returncode == 0 and "warning: cell 0: its interaction points lie ~0.0572 apart" in r.stderr)

        # No data loss through the output path: inputs are never overwritten, an existing
        # trajectory only with --force, and unusable paths are named with the reason.
        scenario_text = open(good).read()
        r = run(driver, [good, "--output", good, "--force"])
        checks["--output equal to the scenario: refused, scenario intact"] = (
            r.returncode == 1 and "would overwrite the input file" in r.stderr and open(good).read() == scenario_text)
        frames_before = Trajectory(out).frames
        with open(good.replace("good.yaml", "self.yaml"), "w") as f:
            f.write(GOOD + f"output: {out}\n")
        r = run(driver, [good.replace("good.yaml", "self.yaml"), "--restart", out + ":1"])
        checks["restart into its own source: refused, source intact"] = (
            r.returncode == 1 and "would overwrite the input file" in r.stderr and Trajectory(out).frames == frames_before)
        r = run(driver, [good, "--set", "time.end=0.25", "--output", out])
        checks["existing trajectory without --force: refused, intact"] = (
            r.returncode == 1 and "exists (pass --force" in r.stderr and Trajectory(out).frames == frames_before)
        again = os.path.join(tmp, "again.h5")
        run(driver, [good, "--set", "time.end=0.25", "--output", again])
        r = run(driver, [good, "--set", "time.end=0.5", "--output", again, "--force"])
        checks["--force replaces an existing trajectory"] = r.returncode == 0 and Trajectory(again).frames == 3
        for target, reason in [(os.path.join(tmp, "nodir", "x.h5"), "no such directory"), (tmp, "it is a directory"),
                               (os.path.join(good, "x.h5"), "is not a directory")]:
            r = run(driver, [good, "--output", target])
            lines = r.stderr.strip().splitlines()
            checks[f"unusable output path: {reason}"] = r.returncode == 1 and len(lines) == 1 and reason in lines[0]

        # A damaged restart file (metadata overwritten): refused at once, not retried for minutes.
        import shutil
        for offset in (100, 600):
            damaged = os.path.join(tmp, f"damaged{offset}.h5")
            shutil.copy(out, damaged)
            with open(damaged, "r+b") as f:
                f.seek(offset)
                f.write(b"\xff" * 8)
            try:
                r = run(driver, [good, "--restart", damaged, "--output", os.path.join(tmp, "r.h5")], timeout=30)
                lines = r.stderr.strip().splitlines()
                ok = r.returncode == 1 and len(lines) == 1 and f"damaged{offset}.h5: " in lines[0]
            except subprocess.TimeoutExpired:
                ok = False
            checks[f"damaged restart file (bytes at {offset}): one-line error"] = ok

        # Restart frames are whole integers; out-of-range frames are reported as given.
        for frame in ["1.5", "1e1", "x"]:
            r = run(driver, [good, "--restart", f"{out}:{frame}", "--output", os.path.join(tmp, "r.h5")])
            checks[f"restart frame '{frame}' refused"] = r.returncode == 1 and f"expected an integer, got '{frame}'" in r.stderr
        r = run(driver, [good, "--restart", f"{out}:-9", "--output", os.path.join(tmp, "r.h5")])
        checks["restart frame -9 of 3: named as given"] = r.returncode == 1 and "frame -9 does not exist" in r.stderr

        # A restart starts from the consistent velocities (not rest) and continues the counters.
        source = Trajectory(out)
        r = run(driver, [good, "--set", "time.end=1.0", "--restart", out, "--output", os.path.join(tmp, "cont.h5")])
        cont = Trajectory(os.path.join(tmp, "cont.h5"))
        v_src, v_new = source.cells[0]["velocities"][-1], cont.cells[0]["velocities"][0]
        checks["restart frame 0: velocities of the source's frame (1 %)"] = (
            r.returncode == 0 and abs(v_new - v_src).max() < 1e-2 * abs(v_src).max())
        checks["restart /statistics continue the source's counters"] = (
            r.returncode == 0 and cont.statistics[0][0] == source.statistics[-1][0]
            and (cont.statistics[1:, 0] > source.statistics[-1][0]).all())

        # A solver failure mid-run (here: a step budget too small for the first interval): exit 3,
        # one line naming the time and the last good frame, which the file keeps. (A state IDA
        # cannot start from is no longer reachable from valid input: SimulationFailures.*.)
        starved = os.path.join(tmp, "starved.h5")
        r = run(driver, [good, "--set", "integrator.max_steps=3", "--output", starved])
        lines = r.stderr.strip().splitlines()
        kept = Trajectory(starved) if os.path.exists(starved) else None
        checks["solver failure: exit 3, one line, the last good frame kept"] = (
            r.returncode == 3 and len(lines) == 1 and "IDA_TOO_MUCH_WORK" in lines[0]
            and "the last good state is frame 0" in lines[0] and kept is not None and len(kept.time) == 1)

        # A file-size limit reached mid-run: exit 5 naming the frames kept, all of them readable.
        limited = os.path.join(tmp, "limited.h5")
        r = subprocess.run([driver, good, "--set", "time.end=1000", "--set", "time.output_interval=0.05",
                            "--output", limited], capture_output=True, text=True, timeout=120 * SLOWDOWN,
                           preexec_fn=lambda: resource.setrlimit(resource.RLIMIT_FSIZE, (150000, 150000)))
        kept = int(r.stderr.split("frames 0 to ")[1].split()[0]) + 1 if "frames 0 to " in r.stderr else -1
        tr = Trajectory(limited) if r.returncode == 5 else None
        checks["file-size limit: exit 5, every completed frame readable"] = (
            tr is not None and kept > 3 and tr.frames == kept and tr.cells[0]["positions"].shape[0] == kept
            and bool((tr.time[1:] > tr.time[:-1]).all()) and "File too large" in r.stderr)
        sidecar = ET.parse(os.path.join(tmp, "limited.xdmf")).getroot() if tr is not None else None
        checks["file-size limit: the sidecar names only frames in the file"] = (
            sidecar is not None and len(sidecar.findall(".//Grid[@GridType='Uniform']")) <= 2 * kept)

        # Out of memory: check_blas_runtime.py (with each OpenBLAS build).
        r = run(driver, ["--help"])
        checks["--help lists --force and the exit codes"] = r.returncode == 0 and "--force" in r.stdout and "5 output" in r.stdout
        r = run(driver, [good, "--output"])
        checks["option without its value: usage error, exit 2"] = r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1

        # Restart from a mismatched mesh.
        r = run(driver, [good, "--set", "cells.0.level=2", "--restart", out, "--output", os.path.join(tmp, "z.h5")])
        checks["restart with another mesh is refused"] = r.returncode != 0 and "vertices in the restart file" in r.stderr

        # A restart file whose remeshed cell names a vertex her control points do not have.
        remeshing = good.replace("good.yaml", "remeshing.yaml")
        with open(remeshing, "w") as f:
            f.write("time: {end: 0.25, output_interval: 0.25}\nintegrator: {method: ida}\n"
                    "cells:\n  - {semi_axes: [2.6, 0.62, 0.62], level: 2, tension: 1.0, bending_modulus: 0.02,"
                    " viscosity: 1.0, friction: 0.3}\nremeshing: {aspect_ratio: 2.5, method: cgal}\n")
        remeshed = os.path.join(tmp, "remeshed.h5")
        r = run(driver, [remeshing, "--output", remeshed])
        with h5py.File(remeshed, "r+") as f:
            had_new_mesh = r.returncode == 0 and "mesh_1" in f["cells/0"]
            if had_new_mesh:
                f["cells/0/mesh_1/triangles"][0, 1] = 99999
        r = run(driver, [remeshing, "--restart", remeshed, "--output", os.path.join(tmp, "rr.h5")])
        lines = r.stderr.strip().splitlines()
        checks["restart file with a bad triangle of a remeshed cell: one-line error naming the cell"] = (
            had_new_mesh and r.returncode == 1 and len(lines) == 1 and "remeshed.h5: cell 0" in lines[0]
            and "names vertex 99999" in lines[0])

        # Kill a longer run after a few frames: every completed frame stays readable.
        killed = os.path.join(tmp, "killed.h5")
        p = subprocess.Popen([driver, good, "--set", "time.end=1000", "--set", "time.output_interval=0.05",
                              "--set", "cells.0.level=2", "--output", killed],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.time() + 60 * SLOWDOWN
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
