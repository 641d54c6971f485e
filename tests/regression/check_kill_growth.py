#!/usr/bin/env python3
"""kill -9 during growth: the writer closes and reopens the trajectory when cells are born (and
a remeshed cell gets a new group), so a growing aggregate is killed at >= 10 moments — at
random points of its run and just before, at and after each division and remesh — and each
time every completed frame must be readable, a restart from the last one must exit 0, and the
continued run must end where the uninterrupted one ends (to the solver tolerance).

Usage: check_kill_growth.py DRIVER POSTPROC_DIR
"""
import os
import random
import re
import signal
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import SLOWDOWN, report  # noqa: E402

driver, postproc = sys.argv[1:3]
sys.path.insert(0, postproc)
from activesurf.trajectory import Trajectory  # noqa: E402

INTERVAL = 0.1
# One cell that divides (random plane) at t = 1 on a level-1 mesh that the remeshing event
# watches: both daughters are refitted 0.004 later, so the kills after it restart cells with
# the event's memory; tight tolerances so that a restarted run can be compared. ~10 s a run.
SCENARIO = f"""time: {{end: 1.5, output_interval: {INTERVAL}}}
integrator: {{method: ida, relative_tolerance: 1.0e-7, absolute_tolerance: 1.0e-9}}
adhesion: {{depth: 5.0, width: 0.1, r_min: 0.3, skin: 0.1, quadrature_subdivisions: 1}}
remeshing: {{aspect_ratio: 2.2}}
growth: {{cycle_time: 1.0, seed: 3, max_cells: 8}}
cells:
  - {{radius: 1.0, level: 1, tension: 1.0, viscosity: 1.0, friction: 0.3}}
"""


def frames_in(path):
    try:
        return Trajectory(path).frames
    except Exception:
        return 0


def readable(path):
    """Every completed frame of every cell read back and finite, frames in time order."""
    tr = Trajectory(path)
    ok = tr.frames >= 1 and bool((np.diff(tr.time) > 0).all())
    for f in range(tr.frames):
        for c, row in tr.living(f):
            ok = ok and np.isfinite(c["positions"][row]).all() and np.isfinite(c["pressure"][row])
    return ok, tr


def final_positions(tr):
    return {c["id"]: c["positions"][row] for c, row in tr.living(tr.frames - 1)}


checks = {}
with tempfile.TemporaryDirectory() as tmp:
    scenario = os.path.join(tmp, "growth.yaml")
    with open(scenario, "w") as f:
        f.write(SCENARIO)
    reference = os.path.join(tmp, "reference.h5")
    start = time.time()
    r = subprocess.run([driver, scenario, "--output", reference], capture_output=True, text=True,
                       timeout=600 * SLOWDOWN)
    wall = time.time() - start
    if r.returncode != 0:
        sys.exit(f"the uninterrupted run failed ({r.returncode}):\n{r.stdout}\n{r.stderr}")
    ref = Trajectory(reference)
    events = [(float(m.group(2)), m.group(1)) for m in
              re.finditer(r"^(division|remeshing) at t = ([0-9.]+)", r.stdout, re.M)]
    kinds = {k for _, k in events}
    print(f"uninterrupted: {ref.frames} frames, {len(ref.living(-1))} cells at the end, {wall:.1f} s; events: "
          + ", ".join(f"{k} at {t:g}" for t, k in events))
    checks["the run divides (and the kills land around divisions)"] = "division" in kinds

    # Kill moments: the frame counts just before, at and after each event's frame (the file is
    # closed and reopened there), and random points in between; each kill lands a random
    # fraction of a frame after that count is reached.
    rng = random.Random(5)
    targets = set()
    for t, _ in events:
        k = int(round(t / INTERVAL))
        targets.update({k, k + 1, k + 2})
    while len(targets) < 10 or len([x for x in targets if x not in {int(round(t / INTERVAL)) for t, _ in events}]) < 4:
        targets.add(rng.randrange(2, ref.frames - 1))
    targets = [("frame", x) for x in sorted(targets) if 1 <= x < ref.frames]
    # And a few at random wall-clock moments of the run, wherever the writer is then. The
    # uninterrupted run's wall time is only a guide (CI runs other tests beside it), so the
    # moments stay in its first 60 %, and a run that still ends by itself first is a missed
    # kill, not a failure, as long as it exits 0 with every frame written.
    targets += [("second", rng.uniform(0.05, 0.6) * wall) for _ in range(3)]
    per_frame = wall / ref.frames
    results = []
    landed = 0
    for n, (unit, target) in enumerate(targets):
        killed = os.path.join(tmp, f"killed{n}.h5")
        p = subprocess.Popen([driver, scenario, "--output", killed], stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)
        # The polling reader holds the file open again and again, also while the writer closes
        # and reopens it at the division: the run must not notice it.
        started = time.time()
        deadline = started + 300 * SLOWDOWN
        if unit == "frame":
            while time.time() < deadline and frames_in(killed) < target and p.poll() is None:
                time.sleep(0.02)
            time.sleep(rng.uniform(0, min(per_frame, 0.3)))
        else:
            while time.time() < started + target and p.poll() is None:
                frames_in(killed)
                time.sleep(0.02)
        ended_early = p.poll()
        p.send_signal(signal.SIGKILL)
        p.wait()
        ok, tr = readable(killed)
        cont = os.path.join(tmp, f"continued{n}.h5")
        rr = subprocess.run([driver, scenario, "--restart", killed, "--output", cont], capture_output=True, text=True,
                            timeout=600 * SLOWDOWN)
        same = False
        gap = float("nan")
        if rr.returncode == 0:
            a, b = final_positions(ref), final_positions(Trajectory(cont))
            same = a.keys() == b.keys() and all(a[c].shape == b[c].shape for c in a)
            if same:
                gap = max(float(np.abs(a[c] - b[c]).max()) for c in a)
                same = gap < 1e-4
        aim = f"frame {target}" if unit == "frame" else f"{target:.2f} s"
        print(f"kill {n}: at frame {tr.frames} (aimed at {aim}), readable {ok}, restart exit {rr.returncode}, "
              f"end differs from the uninterrupted run by {gap:.2e}" + ("" if rr.returncode == 0 else ": " + rr.stderr.strip()))
        clean_end = ended_early == 0 and tr.frames == ref.frames
        results.append((ok and (ended_early is None or clean_end), rr.returncode, same))
        landed += ended_early is None
        if ended_early is not None:
            print(f"kill {n}: the run ended by itself (exit {ended_early}, {tr.frames} of {ref.frames} frames) "
                  "while a reader polled its file")
    checks[f"{landed} of {len(results)} kills landed (>= 10); no run stopped early by a polling reader, "
           "every completed frame readable"] = landed >= 10 and all(ok for ok, _, _ in results)
    checks[f"{len(results)} kills: every restart from the last frame exits 0"] = all(code == 0 for _, code, _ in results)
    checks[f"{len(results)} kills: every continued run ends as the uninterrupted one (same cells, 1e-4)"] = all(
        same for _, _, same in results)
sys.exit(report(checks))
