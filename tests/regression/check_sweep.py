#!/usr/bin/env python3
"""activesurf-sweep end to end: the grid's runs get their values, the summary's rows are the
runs' physics, a failing run is a row, a rerun does no work, an interrupted sweep resumes to
the uninterrupted summary, and bad sweeps are refused naming the key or the run.

Usage: check_sweep.py ACTIVESURF_SWEEP POSTPROC_DIR [SWEEP_FILE ...]
The sweep files given (the repository's yaml/sweeps) must pass --check: every run valid.
"""
import csv
import json
import math
import os
import signal
import subprocess
import sys
import tempfile
import time

sweep_command, postproc = sys.argv[1:3]
shipped = sys.argv[3:]
sys.path.insert(0, postproc)
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from activesurf.trajectory import Trajectory  # noqa: E402
from checks import SLOWDOWN  # noqa: E402
import yaml  # noqa: E402

failures = 0


def check(ok, what):
    global failures
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    failures += not ok


def sweep(args, **kw):
    return subprocess.run([sweep_command] + args, capture_output=True, text=True, timeout=600 * SLOWDOWN, **kw)


def summary(folder):
    with open(os.path.join(folder, "summary.csv")) as f:
        return list(csv.DictReader(f))


# An ellipsoid of volume 4 pi / 3 relaxing to the unit sphere: at rest P = 2 gamma / R (no
# bending), so the pressure column must follow the varied tension.
ELLIPSOID = """time: {end: 1.0, output_interval: 0.5, equilibrium_speed: 0}
integrator: {method: ida, relative_tolerance: 1.0e-6, absolute_tolerance: 1.0e-8}
cells:
  - {center: [0, 0, 0], semi_axes: [1.2, 0.9128709292, 0.9128709292], level: LEVEL, tension: 1.0,
     bending_modulus: 0.0, viscosity: 1.0, friction: 0.1}
output: cell.h5
"""


def grid_and_physics(tmp):
    with open(os.path.join(tmp, "cell.yaml"), "w") as f:
        f.write(ELLIPSOID.replace("LEVEL", "2"))
    with open(os.path.join(tmp, "grid.yaml"), "w") as f:
        f.write("scenario: cell.yaml\nset: {time.end: 6}\n"
                "vary:\n  cells.0.tension: [1, 2.5]\n  integrator.max_steps: [3, 100000]\n"
                "observables: [time, cells, pressure, reduced_volume, mean_speed, contact_fraction, 'pressure:0']\n")
    out = os.path.join(tmp, "grid")
    r = sweep([os.path.join(tmp, "grid.yaml"), "--output", out, "--check"])
    check(r.returncode == 0 and "ok, 4 of 4 runs to run" in r.stdout and r.stdout.count(": to run: --set time.end=6") == 4
          and not os.path.exists(out), "--check lists the runs to come and creates nothing")
    r = sweep([os.path.join(tmp, "grid.yaml"), "--output", out, "--jobs", "2"])
    rows = summary(out)
    check(r.returncode == 3, f"a failing run makes the sweep exit 3 (got {r.returncode}: {r.stderr.strip()})")
    check([row["name"] for row in rows] == ["tension=1_max_steps=3", "tension=1_max_steps=100000",
                                            "tension=2.5_max_steps=3", "tension=2.5_max_steps=100000"],
          "one row per combination, in grid order, named key=value")
    check(len(r.stdout.strip().splitlines()) == 2 * 4 + 1, "a line when each run starts and ends, and a last line")
    for row in rows:
        tension = float(row["cells.0.tension"])
        config = yaml.safe_load(Trajectory(os.path.join(out, row["name"] + ".h5")).configuration)
        check(float(config["cells"][0]["tension"]) == tension and config["time"]["end"] == 6 and
              config["integrator"]["max_steps"] == int(row["integrator.max_steps"]),
              f"{row['name']}: the run's stored scenario has the row's values and the fixed set:")
        if row["integrator.max_steps"] == "3":
            check(row["exit"] == "3" and "IDA_TOO_MUCH_WORK" in row["message"] and "last good state" in row["message"],
                  f"{row['name']}: exit 3 with the solver's reason in the row ({row['exit']}: {row['message']})")
            check(float(row["time"]) < 6, f"{row['name']}: observables of the last good frame (t = {row['time']})")
            continue
        check(row["exit"] == "0" and row["message"] == "", f"{row['name']}: exit 0")
        tr = Trajectory(os.path.join(out, row["name"] + ".h5"))
        c = tr.cells[0]
        check(float(row["time"]) == 6.0 == tr.time[-1] and row["cells"] == "1", f"{row['name']}: time 6, 1 cell")
        check(float(row["pressure"]) == float(row["pressure:0"]) == c["pressure"][-1],
              f"{row['name']}: pressure is the last frame's")
        laplace = 2 * tension / 1.0
        check(abs(float(row["pressure"]) / laplace - 1) < 2e-3, f"{row['name']}: P = {row['pressure']} ~ 2 gamma / R = {laplace}")
        check(abs(float(row["reduced_volume"]) - 1) < 2e-3 and float(row["mean_speed"]) < 1e-2 and
              float(row["contact_fraction"]) == 0.0, f"{row['name']}: at rest a sphere (v = {row['reduced_volume']}, "
              f"speed {row['mean_speed']})")

    # A second run of the same command does no work.
    stamps = {n: os.stat(os.path.join(out, n)).st_mtime_ns for n in os.listdir(out) if not n.startswith("summary")}
    again = sweep([os.path.join(tmp, "grid.yaml"), "--output", out])
    check(again.returncode == 3 and again.stdout.count("done earlier") == 4 and "started" not in again.stdout,
          "a rerun reports every run done earlier and starts none")
    check(stamps == {n: os.stat(os.path.join(out, n)).st_mtime_ns for n in stamps}, "a rerun touches no run's file")
    check(summary(out) == rows, "a rerun writes the same summary")
    r = sweep([os.path.join(tmp, "grid.yaml"), "--output", out, "--check"])
    check(r.returncode == 0 and "ok, 0 of 4 runs to run" in r.stdout, "--check after the sweep: nothing to run")

    # Changed settings are not mixed in.
    text = open(os.path.join(tmp, "grid.yaml")).read().replace("time.end: 6", "time.end: 5")
    with open(os.path.join(tmp, "changed.yaml"), "w") as f:
        f.write(text)
    r = sweep([os.path.join(tmp, "changed.yaml"), "--output", out])
    check(r.returncode == 1 and "made with other settings" in r.stderr and ".json" in r.stderr,
          "a sweep with other settings into the same folder is refused: " + r.stderr.strip())


def bad_input(tmp):
    cases = [
        ("scenario: cell.yaml\nvary: {cells.0.tension: [1, -1]}\n",
         "run tension=-1: ", "cells[0].tension: must be positive"),
        ("scenario: cell.yaml\nvary: {cells.0.tensoin: [1]}\n", "run tensoin=1: ", "tensoin"),
        ("scenario: cell.yaml\nvary: {cells.0.tension: [1]}\nobservables: [presure]\n", "observables[0]: ", "presure"),
        ("scenario: nowhere.yaml\n", "scenario: ", "nowhere.yaml"),
    ]
    for k, (text, where, what) in enumerate(cases):
        path = os.path.join(tmp, f"bad{k}.yaml")
        with open(path, "w") as f:
            f.write(text)
        r = sweep([path, "--output", os.path.join(tmp, f"bad{k}")])
        lines = r.stderr.strip().splitlines()
        check(r.returncode == 1 and len(lines) == 1 and where in lines[0] and what in lines[0] and path in lines[0] and
              not os.path.exists(os.path.join(tmp, f"bad{k}", "summary.csv")),
              f"refused before any run: {lines}")
    for args, what in [(["--jobs", "0"], "--jobs"), (["--run-command", "/nowhere/run"], "--run-command"), ([], "--output")]:
        r = sweep([os.path.join(tmp, "grid.yaml")] + (["--output", os.path.join(tmp, "x")] if args else []) + args)
        check(r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and what in r.stderr,
              f"bad command line {args}: exit 2 naming {what}: {r.stderr.strip()}")


def ranks(tmp):
    # ranks: N launches each run as `MPIRUN -np N activesurf-run ...`; a stand-in launcher
    # records how it was called and runs the rest serially.
    launcher = os.path.join(tmp, "fake-mpirun")
    calls = os.path.join(tmp, "mpirun-calls")
    with open(launcher, "w") as f:
        f.write(f'#!/bin/sh\necho "$@" >> {calls}\nshift 2\nexec "$@"\n')
    os.chmod(launcher, 0o755)
    with open(os.path.join(tmp, "ranks.yaml"), "w") as f:
        f.write("scenario: cell.yaml\nvary: {cells.0.tension: [1, 2]}\nranks: 3\nobservables: [time]\n")
    r = sweep([os.path.join(tmp, "ranks.yaml"), "--output", os.path.join(tmp, "ranks"), "--mpirun", launcher])
    lines = open(calls).read().splitlines() if os.path.exists(calls) else []
    check(r.returncode == 0 and len(lines) == 2 and all(l.startswith("-np 3 ") and "activesurf-run" in l for l in lines),
          f"ranks: 3 runs each under the launcher with -np 3 ({lines})")


def interrupted(tmp):
    # Level 3, 30 frames: ~8 s per run on 2 cores, long enough to be killed in the middle.
    with open(os.path.join(tmp, "slow.yaml"), "w") as f:
        f.write(ELLIPSOID.replace("LEVEL", "3").replace("end: 1.0, output_interval: 0.5", "end: 3.0, output_interval: 0.1"))
    with open(os.path.join(tmp, "resume.yaml"), "w") as f:
        f.write("scenario: slow.yaml\nvary: {cells.0.tension: [1, 1.5]}\n"
                "observables: [time, pressure, reduced_volume, largest_centre_distance, mean_speed]\n")
    whole, cut = os.path.join(tmp, "whole"), os.path.join(tmp, "cut")
    check(sweep([os.path.join(tmp, "resume.yaml"), "--output", whole]).returncode == 0, "the uninterrupted sweep ends")
    reference = summary(whole)
    # Kill the sweep and its run (the whole process group, as a machine stop would) while the
    # second run is half-way.
    p = subprocess.Popen([sweep_command, os.path.join(tmp, "resume.yaml"), "--output", cut],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    second = os.path.join(cut, "tension=1.5.h5")
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline:
        try:
            if len(Trajectory(second).time) >= 12:
                break
        except (OSError, ValueError, KeyError):
            pass
        time.sleep(0.2)
    os.killpg(p.pid, signal.SIGKILL)
    p.wait()
    first_stamp = os.stat(os.path.join(cut, "tension=1.h5")).st_mtime_ns
    frames_at_kill = len(Trajectory(second).time)
    check(10 <= frames_at_kill < 31 and not os.path.exists(os.path.join(cut, "tension=1.5.json")),
          f"killed the second run after {frames_at_kill} of 31 frames")
    r = sweep([os.path.join(tmp, "resume.yaml"), "--output", cut])
    check(r.returncode == 0 and "tension=1: done earlier" in r.stdout and "continued from tension=1.5.part1.h5" in r.stdout,
          "the rerun skips the completed run and continues the interrupted one: " + r.stdout.replace("\n", " | "))
    check(os.stat(os.path.join(cut, "tension=1.h5")).st_mtime_ns == first_stamp, "the completed run's file is untouched")
    part = Trajectory(os.path.join(cut, "tension=1.5.part1.h5"))
    rest = Trajectory(second)
    check(len(part.time) >= frames_at_kill and rest.time[0] == part.time[-1] and rest.time[-1] == 3.0,
          f"the earlier frames kept in part1 (to t = {part.time[-1]:.2f}), the run continued from its last frame")
    record = json.load(open(os.path.join(cut, "tension=1.5.json")))
    check(record["parts"] == ["tension=1.5.part1.h5"], "the run's record lists its earlier file")
    resumed = summary(cut)
    check([r["name"] for r in resumed] == [r["name"] for r in reference], "same rows as the uninterrupted sweep")
    for a, b in zip(resumed, reference):
        # Positions to the solver's tolerance. The speed is a derivative: IDA controls the
        # positions' local error (~1e-6 here), so the BDF velocities carry about that error
        # over the step size, and near rest the steps are ~0.1 long: 1e-5 (against 0.1 at
        # the start). A CI run saw 1.54e-5 against 1.65e-5.
        same = all(math.isclose(float(a[k]), float(b[k]), rel_tol=1e-5, abs_tol=1e-7)
                   for k in ("time", "pressure", "reduced_volume", "largest_centre_distance"))
        same = same and math.isclose(float(a["mean_speed"]), float(b["mean_speed"]), abs_tol=1e-5)
        check(same and a["exit"] == b["exit"] == "0", f"{a['name']}: summary equals the uninterrupted one to solver tolerance "
              f"(P {a['pressure']} vs {b['pressure']}, speed {a['mean_speed']} vs {b['mean_speed']})")
    xdmf = open(os.path.join(cut, "tension=1.5.part1.xdmf")).read()
    check("tension=1.5.part1.h5:" in xdmf and ">tension=1.5.h5:" not in xdmf, "the earlier file keeps a sidecar pointing at it")


def shipped_sweeps(tmp):
    for path in shipped:
        r = sweep([path, "--output", os.path.join(tmp, "never-created"), "--check"])
        check(r.returncode == 0 and " runs to run" in r.stdout and not os.path.exists(os.path.join(tmp, "never-created")),
              f"{os.path.basename(path)}: every run passes activesurf-run --check ({r.stderr.strip() or r.stdout.splitlines()[-1]})")


def main():
    with tempfile.TemporaryDirectory() as tmp:
        shipped_sweeps(tmp)
        grid_and_physics(tmp)
        bad_input(tmp)
        ranks(tmp)
        interrupted(tmp)
    print(f"{failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
