#!/usr/bin/env python3
"""activesurf-run under mpirun: a 4-cell cluster, the doublet, two dividing cells (2 -> 4) and
two cells of which one is remeshed at a located root, on 1 (--distributed, the cluster), 2 and
3 ranks give the serial direct run's trajectory (and remeshing time) to the solvers'
tolerance, in a file with every dataset of the serial one (each equal to it: the ranks
compute their own cells' frame data, rank 0 gathers it); the Euler reference on 2 and 3
ranks gives the serial Euler run's; a 2-rank run restarted on 1 and on 3 ranks continues like
the uninterrupted serial run; the intersection guard refuses overlapping cells and stops a
folding doublet at the serial run's frame; a linear solver that cannot run distributed is
refused.

Usage: check_mpi_run.py DRIVER POSTPROC_DIR MPIEXEC
"""
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import SLOWDOWN, report  # noqa: E402

CELL = ("    level: {level}\n    radius: 1.0\n    tension: 1.0\n    bending_modulus: 0.01\n"
        "    viscosity: 1.0\n    friction: 0.001\n")
HEAD = """time: {{end: 0.6, output_interval: 0.2}}
integrator: {{method: ida, relative_tolerance: 1.0e-6, absolute_tolerance: 1.0e-8}}
adhesion: {{depth: 3.3333333333333335, width: 0.1, r_min: 0.3, skin: 0.1, quadrature_points: 12}}
cells:
"""


def scenario(centres, level):
    return HEAD.format() + "".join(f"  - center: [{x}, {y}, {z}]\n" + CELL.format(level=level) for x, y, z in centres)


# A tetrahedron, every pair in contact at a gap of 0.4 (within the cut-off): already the
# compact arrangement. Planar clusters bifurcate (a square picks a diagonal, a rhombus buckles
# out of plane one way or the other), the branch chosen by round-off: useless for comparing.
A = 0.8485281374238571  # edge 2 sqrt(2) A = 2.4
CLUSTER = scenario([(A, A, A), (A, -A, -A), (-A, A, -A), (-A, -A, A)], 1)
DOUBLET = scenario([(-1.2, 0.0, 0.0), (1.2, 0.0, 0.0)], 2)
# Two cells far apart dividing at t = 0.3: the cell count changes from 2 (one rank of three
# owns nothing) to 4, and the run repartitions.
GROWTH = """time: {end: 0.5, output_interval: 0.25}
integrator: {method: ida, relative_tolerance: 1.0e-7, absolute_tolerance: 1.0e-9}
adhesion: {depth: 3.3333333333333335, width: 0.1, r_min: 0.3, skin: 0.1, quadrature_subdivisions: 1}
growth: {cycle_time: 0.3, separation: 0.2, division_plane: [0, 0, 1]}
cells:
  - {center: [0, 0, 0], radius: 1.0, level: 1, tension: 1.0, viscosity: 1.0, friction: 0.3}
  - {center: [5, 0, 0], radius: 1.0, level: 1, tension: 1.0, viscosity: 1.0, friction: 0.3}
"""

# Two cells far apart; the second's tension gradient shears her triangles past the remeshing
# threshold between two outputs, at a root IDA locates. Her rank evaluates the event function
# on her own cells, the others on theirs (one reduction): every rank must stop at the serial
# run's root.
REMESH = """time: {end: 6.0, output_interval: 2.0}
integrator: {method: ida, relative_tolerance: 1.0e-6, absolute_tolerance: 1.0e-8}
remeshing: {aspect_ratio: 2.0}
cells:
  - {center: [-3, 0, 0], radius: 1.0, level: 1, tension: 1.0, viscosity: 1.0, friction: 0.5}
  - {center: [3, 0, 0], radius: 1.0, level: 1, tension: 1.0, viscosity: 1.0, friction: 0.5,
     tension_pattern: [{A: 0, a: 0, value: 3.5449077018110318}, {A: 1, a: 0, value: 1.5}]}
"""


def run(driver, mpiexec, ranks, yaml_path, out, *extra):
    """Runs the driver (under mpiexec on `ranks` ranks, or alone); (exit 0, its stdout)."""
    cmd = [driver, yaml_path, "--output", out, "--force", *extra]
    if ranks is not None:
        cmd = [mpiexec, "--oversubscribe", "-np", str(ranks)] + cmd
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=600 * SLOWDOWN)
    if p.returncode != 0:
        print(" ".join(cmd), "->", p.returncode, p.stderr.strip()[-400:])
    return p.returncode == 0, p.stdout


def remesh_times(log):
    """The times of the remeshings a run's log reports."""
    return [float(line.split("t = ")[1].split(":")[0]) for line in log.splitlines() if line.startswith("remeshing at t = ")]


def largest_difference(a, b):
    """Largest difference of the positions of every cell in every frame it lives in, relative
    to the largest motion of the serial run; None when the files differ in cells or shapes."""
    with h5py.File(a, "r") as fa, h5py.File(b, "r") as fb:
        if sorted(fa["cells"]) != sorted(fb["cells"]) or fa["time"].shape != fb["time"].shape:
            return None
        diff, moved = 0.0, 0.0
        for c in fa["cells"]:
            pa, pb = np.asarray(fa["cells"][c]["positions"]), np.asarray(fb["cells"][c]["positions"])
            if pa.shape != pb.shape:
                return None
            diff = max(diff, np.abs(pa - pb).max())
            moved = max(moved, np.abs(pa - pa[0]).max())
        return diff / moved


def same_datasets(a, b):
    """Every dataset and attribute name of a is in b with the same shape."""
    names = {}
    with h5py.File(a, "r") as fa, h5py.File(b, "r") as fb:
        fa.visititems(lambda n, o: names.setdefault(n, o.shape if isinstance(o, h5py.Dataset) else None))
        for n, shape in names.items():
            if n not in fb or (shape is not None and fb[n].shape != shape):
                print("differs:", n)
                return False
            if set(fa[n].attrs) != set(fb[n].attrs):
                print("attributes differ:", n)
                return False
    return True


def largest_dataset_difference(a, b):
    """Largest difference over every numeric dataset under /cells (positions, velocities, the
    scalars, the limit surfaces), each relative to its largest magnitude in a: the ranks
    compute their cells' frame data and rank 0 gathers it, so a cell's data written in
    another's place differs by O(1). None when the files differ in shape."""
    worst = 0.0
    with h5py.File(a, "r") as fa, h5py.File(b, "r") as fb:
        names = []
        fa["cells"].visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) and o.dtype.kind == "f" else None)
        for n in names:
            x, y = np.asarray(fa["cells"][n]), np.asarray(fb["cells"].get(n, np.empty(0)))
            if x.shape != y.shape:
                return None
            scale = np.abs(x).max()
            if scale > 0:
                worst = max(worst, np.abs(x - y).max() / scale)
    return worst


def main():
    driver, postproc, mpiexec = sys.argv[1:4]
    sys.path.insert(0, postproc)
    os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")  # CI runs as root
    os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    checks = {}
    # Positions agree to ~1e-6 of the motion at rtol 1e-6 (measured: 2e-7 for the cluster at
    # rtol 1e-7 in test_distributed_ida); a neighbour's force missing across ranks changes
    # them by a sizeable part of the motion.
    tolerance = 1e-4
    with tempfile.TemporaryDirectory() as d:
        for name, text, counts in (("cluster", CLUSTER, (1, 2, 3)), ("doublet", DOUBLET, (2, 3)),
                                   ("growth", GROWTH, (2, 3)), ("remesh", REMESH, (2, 3))):
            y = os.path.join(d, name + ".yaml")
            with open(y, "w") as f:
                f.write(text)
            serial = os.path.join(d, name + "_serial.h5")
            ok, log = run(driver, mpiexec, None, y, serial)
            checks[f"{name}: the serial run completes"] = ok
            serial_remeshes = remesh_times(log)
            if name == "remesh":
                # at a located root, not at an output time
                checks["remesh: the serial run remeshes once, between outputs"] = (
                    len(serial_remeshes) == 1 and abs(serial_remeshes[0] / 2 - round(serial_remeshes[0] / 2)) > 1e-3)
            for n in counts:
                out = os.path.join(d, f"{name}_np{n}.h5")
                extra = ("--distributed",) if n == 1 else ()
                ran, log = run(driver, mpiexec, n, y, out, *extra)
                if name == "remesh":
                    times = remesh_times(log) if ran else []
                    print(f"remeshings at t = {serial_remeshes} serial, {times} on {n} ranks")
                    checks[f"remesh: {n} ranks remesh where the serial run does"] = (
                        len(times) == len(serial_remeshes) == 1 and abs(times[0] - serial_remeshes[0]) < 1e-4)
                rel = largest_difference(serial, out) if ran and ok else None
                print(f"{name} on {n} rank(s): positions differ from the serial run by {rel} of the motion")
                checks[f"{name} on {n} rank(s) equals the serial run"] = rel is not None and rel < tolerance
                if n == 2:
                    checks[f"{name}: the 2-rank file has every dataset of the serial one"] = ran and same_datasets(serial, out)
                if n >= 2:
                    # Velocities agree less closely than positions (rates of the snapping cells).
                    every = largest_dataset_difference(serial, out) if ran and ok else None
                    print(f"{name} on {n} ranks: every cell dataset differs by {every} of its magnitude")
                    checks[f"{name} on {n} ranks: every cell dataset equals the serial run's"] = (
                        every is not None and every < 1e-3)
            if name == "cluster":
                # The overlapping cell blocks (rows fetched across ranks) give the same run.
                for n in (2, 3):
                    out = os.path.join(d, f"{name}_overlap_np{n}.h5")
                    ran, _ = run(driver, mpiexec, n, y, out, "--set", "integrator.distributed_preconditioner=overlap")
                    rel = largest_difference(serial, out) if ran and ok else None
                    print(f"{name} on {n} ranks, overlapping cell blocks: positions differ by {rel} of the motion")
                    checks[f"{name} on {n} ranks with the overlapping cell blocks equals the serial run"] = (
                        rel is not None and rel < tolerance)
        # The Euler reference distributed: the same fixed steps, each solved to the Newton
        # tolerance (1e-10), so the trajectories agree far below the IDA tolerance (measured
        # 9e-12 of the motion). More friction than above: at 0.001 the cells snap together
        # faster than a fixed dt = 0.01 resolves, and Newton fails in the serial run too.
        y = os.path.join(d, "euler.yaml")
        with open(y, "w") as f:
            f.write(CLUSTER.replace("method: ida,", "method: euler, dt: 0.01,").replace("end: 0.6", "end: 0.2")
                    .replace("friction: 0.001", "friction: 0.3"))
        serial = os.path.join(d, "euler_serial.h5")
        ok, _ = run(driver, mpiexec, None, y, serial)
        for n in (2, 3):
            out = os.path.join(d, f"euler_np{n}.h5")
            ran, _ = run(driver, mpiexec, n, y, out)
            rel = largest_difference(serial, out) if ran and ok else None
            print(f"euler cluster on {n} ranks: positions differ from the serial run by {rel} of the motion")
            checks[f"euler: the cluster on {n} ranks equals the serial Euler run"] = rel is not None and rel < 1e-7
        # Restart on another rank count: from frame 1 (t = 0.2) of the 2-rank cluster run.
        y = os.path.join(d, "cluster.yaml")
        source = os.path.join(d, "cluster_np2.h5")
        serial = os.path.join(d, "cluster_serial.h5")
        for n in (None, 3):
            out = os.path.join(d, f"restart_{n}.h5")
            ran, _ = run(driver, mpiexec, n, y, out, "--restart", source + ":1")
            with h5py.File(serial, "r") as fs:
                expected = {c: np.asarray(fs["cells"][c]["positions"])[-1] for c in fs["cells"]}
                moved = max(np.abs(np.asarray(fs["cells"][c]["positions"])[-1] - np.asarray(fs["cells"][c]["positions"])[0]).max()
                            for c in fs["cells"])
            rel = None
            if ran:
                with h5py.File(out, "r") as fr:
                    rel = max(np.abs(np.asarray(fr["cells"][c]["positions"])[-1] - expected[c]).max() for c in expected) / moved
            label = "1 rank" if n is None else f"{n} ranks"
            print(f"2-rank run restarted at t = 0.2 on {label}: final positions differ by {rel} of the motion")
            checks[f"a 2-rank run restarts on {label} and continues like the uninterrupted run"] = (
                rel is not None and rel < tolerance)
        # The intersection guard's decisions on 2 and 3 ranks, each rank checking her own cells:
        # cells placed through each other are refused before any step (exit 4, no file), and
        # a doublet far past the buckling threshold (D~ = 1, level 1) folds through itself and
        # is stopped at the frame where the serial run stops (exit 4, that frame saved).
        y = os.path.join(d, "overlapping.yaml")
        with open(y, "w") as f:
            f.write(scenario([(-0.9, 0.0, 0.0), (0.9, 0.0, 0.0)], 1))
        doublet = os.path.join(os.path.dirname(os.path.abspath(postproc)), "yaml", "doublet.yaml")
        folding = ["--set", "cells.0.level=1", "--set", "cells.1.level=1", "--set", "adhesion.depth=33.3",
                   "--set", "time.end=2", "--set", "time.output_interval=0.05"]

        def guarded(ranks, path, out, *extra):
            cmd = [driver, path, "--output", out, "--force", *extra]
            if ranks is not None:
                cmd = [mpiexec, "--oversubscribe", "-np", str(ranks)] + cmd
            p = subprocess.run(cmd, capture_output=True, text=True, timeout=600 * SLOWDOWN)
            at = p.stderr.split("intersect at t = ")[1].split()[0] if "intersect at t = " in p.stderr else None
            return p, at

        serial_fold, serial_at = guarded(None, doublet, os.path.join(d, "fold_serial.h5"), *folding)
        checks["guard: the serial folding doublet stops with exit 4"] = serial_fold.returncode == 4 and serial_at is not None
        for n in (2, 3):
            p, _ = guarded(n, y, os.path.join(d, f"overlapping_np{n}.h5"))
            checks[f"guard: overlapping cells refused on {n} ranks (exit 4, no file)"] = (
                p.returncode == 4 and "initial surfaces intersect (cell 0 element" in p.stderr
                and not os.path.exists(os.path.join(d, f"overlapping_np{n}.h5")))
            out = os.path.join(d, f"fold_np{n}.h5")
            p, at = guarded(n, doublet, out, *folding)
            print(f"folding doublet: stopped at t = {serial_at} serially, {at} on {n} ranks (exit {p.returncode})")
            last = None
            if os.path.exists(out):
                with h5py.File(out, "r") as f:
                    last = float(np.asarray(f["time"])[-1])
            checks[f"guard: the folding doublet on {n} ranks stops where the serial run does, that frame saved"] = (
                p.returncode == 4 and at is not None and at == serial_at and last is not None and abs(last - float(at)) < 1e-9)
        # A solver that cannot run distributed is refused, naming the key, on every rank.
        for key, value, says in (("linear_solver", "umfpack", "integrator.linear_solver: 'umfpack' cannot run distributed"),
                                 ("linear_solver: krylov, krylov_overlap", "1", "integrator.krylov_overlap:")):
            y = os.path.join(d, "refused.yaml")
            with open(y, "w") as f:
                f.write(DOUBLET.replace("method: ida,", f"method: ida, {key}: {value},"))
            p = subprocess.run([mpiexec, "--oversubscribe", "-np", "2", driver, y, "--output", os.path.join(d, "refused.h5"),
                                "--force"], capture_output=True, text=True, timeout=600 * SLOWDOWN)
            print(f"{key}: {value} on 2 ranks -> exit {p.returncode}: {p.stderr.strip()[-200:]}")
            checks[f"{key}: {value} is refused on 2 ranks with a message naming the key"] = (
                p.returncode != 0 and says in p.stderr)
    return report(checks)


if __name__ == "__main__":
    sys.exit(main())
