#!/usr/bin/env python3
"""The Python package as users get it: installed with Debian's pip into an empty prefix, and
`activesurf-plot snapshot` run from there (and as `python3 -m activesurf` from the source
folder) on a file the C++ writer wrote (tests/support/reference_trajectory.hpp). What was
drawn is checked against that file's formulas: the cells living in the frame (one of them on
its second mesh), their triangles' corners, one colour per cell, and a field's values; and
`activesurf-plot series`' CSV read back column by column against the same formulas.

Usage: check_plot_command.py REFERENCE.h5 POSTPROC_DIR
"""
import csv
import glob
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import report  # noqa: E402

reference, postproc = (os.path.abspath(p) for p in sys.argv[1:3])

# The reference file's formulas (reference_trajectory.hpp) in frame 3, where cell 0 lives on
# its second mesh and cells 2 and 3 (daughters of cell 1) on their first.
FRAME = 3
FIRST_SURFACE = np.array([[0, 4, 5], [4, 1, 6], [5, 6, 2], [4, 6, 5], [0, 5, 7], [7, 8, 3]])
SECOND_SURFACE = ((5 * np.arange(72)) % 14).reshape(24, 3)
SURFACE = {0: SECOND_SURFACE, 2: FIRST_SURFACE, 3: FIRST_SURFACE}
POINTS = {0: 14, 2: 9, 3: 9}


def corners(c):
    i = np.arange(3 * POINTS[c])
    return (0.25 * FRAME - c + i / 256.0).reshape(-1, 3)[SURFACE[c]]


def speeds(c):
    i = np.arange(3 * POINTS[c])
    v = (2.0 * FRAME + 0.5 * c - i / 128.0).reshape(-1, 3)
    return np.linalg.norm(v, axis=1)[SURFACE[c]].mean(axis=1)


def pressure(c, k=FRAME):
    return 1 + 0.125 * k + c / 64.0


def contact_fraction(c, k):
    # contact_area / area: scalar columns 5 and 2 (1 + s + 0.125 k + c / 64).
    return (6 + 0.125 * k + c / 64.0) / (3 + 0.125 * k + c / 64.0)


def series_rows(k):
    """The series CSV's row of frame k, from the formulas (None: undefined there)."""
    living = [0, 1] if k < 2 else [0, 2, 3]
    return {"time": 0.5 * k, "cells": len(living), "steps": k, "pressure:0": pressure(0, k),
            "pressure:1": pressure(1, k) if 1 in living else None,
            "contact_fraction": np.mean([contact_fraction(c, k) for c in living]),
            # Over the interval before frame k, cells living at both ends (0, and 1 before
            # the division): every pressure rises 0.125 per 0.5.
            "pressure_rate": None if k == 0 else 0.25}


def printed_cells(stdout):
    """{id: (triangles, text after the count)} from the command's lines 'cell I: T triangles...'."""
    return {int(m.group(1)): (int(m.group(2)), m.group(3)) for m in
            re.finditer(r"^cell (\d+): (\d+) triangles(.*)$", stdout, re.M)}


checks = {}
with tempfile.TemporaryDirectory() as tmp:
    # pip builds in the source folder it is given: install from a copy.
    source = os.path.join(tmp, "postproc")
    shutil.copytree(postproc, source, ignore=shutil.ignore_patterns("__pycache__", "tests", "*.egg-info", "build"))
    prefix = os.path.join(tmp, "prefix")
    pip = subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "--no-build-isolation", "--no-index",
                          "--prefix", prefix, source], capture_output=True, text=True)
    if pip.returncode != 0:
        sys.exit(f"pip install failed:\n{pip.stdout}\n{pip.stderr}")
    # Debian's pip puts a prefix install under PREFIX/local (its posix_local scheme).
    site = glob.glob(os.path.join(prefix, "**", "python3*", "*-packages"), recursive=True)
    command = next(iter(glob.glob(os.path.join(prefix, "**", "bin", "activesurf-plot"), recursive=True)), "")
    checks["pip installs the package and the activesurf-plot command"] = len(site) == 1 and os.access(command, os.X_OK)
    # From anywhere: a folder that is neither the source nor the prefix.
    env = {**os.environ, "PYTHONPATH": site[0], "PYTHONDONTWRITEBYTECODE": "1"}
    elsewhere = os.path.join(tmp, "elsewhere")
    os.mkdir(elsewhere)
    # pip installs activesurf-sweep too: it runs, and refuses a missing sweep file in one line.
    sweeper = os.path.join(os.path.dirname(command), "activesurf-sweep")
    swept = subprocess.run([sweeper, "nowhere.yaml", "--output", "out", "--run-command", sys.executable],
                           capture_output=True, text=True, env=env, cwd=elsewhere) if os.access(sweeper, os.X_OK) else None
    checks["pip installs the activesurf-sweep command"] = (
        swept is not None and swept.returncode == 1 and "nowhere.yaml: cannot open file" in swept.stderr)

    by_pressure = subprocess.run([command, "snapshot", reference, "--frame", str(FRAME), "--field", "pressure",
                                  "--png", "p.png"], capture_output=True, text=True, env=env, cwd=elsewhere)
    cells = printed_cells(by_pressure.stdout)
    checks["the installed command draws the cells living in the frame, on the frame's mesh"] = (
        by_pressure.returncode == 0 and {c: n for c, (n, _) in cells.items()} == {c: len(SURFACE[c]) for c in SURFACE})
    checks["the installed command colours by the cells' pressures"] = all(
        abs(float(cells[c][1].split()[-1]) - pressure(c)) < 1e-5 for c in SURFACE) if cells.keys() == SURFACE.keys() else False
    with open(os.path.join(elsewhere, "p.png"), "rb") as f:
        checks["the installed command writes a PNG picture"] = f.read(8) == b"\x89PNG\r\n\x1a\n"
    by_speed = subprocess.run([command, "snapshot", reference, "--time", str(0.5 * FRAME), "--field", "speed",
                               "--png", "s.png"], capture_output=True, text=True, env=env, cwd=elsewhere)
    ranges = {c: [float(x) for x in re.findall(r"[-+0-9.e]+", text.split("speed")[-1])]
              for c, (_, text) in printed_cells(by_speed.stdout).items()}
    checks["--time picks the frame; the speed field's range per cell is that of the file's velocities"] = (
        by_speed.returncode == 0 and ranges.keys() == SURFACE.keys() and
        all(np.allclose(ranges[c], [speeds(c).min(), speeds(c).max()], rtol=1e-5) for c in SURFACE))
    bad = subprocess.run([command, "snapshot", reference, "--frame", "9"], capture_output=True, text=True, env=env,
                         cwd=elsewhere)
    checks["a frame the file does not have is one line and exit 1"] = (
        bad.returncode == 1 and "frames 0 to 4" in bad.stderr and len(bad.stderr.strip().splitlines()) == 1)

    # What draw() put on the axes, from the installed package.
    probe = (
        "import sys, numpy as np, matplotlib; matplotlib.use('Agg'); import matplotlib.pyplot as plt\n"
        "from activesurf.commands.snapshot import draw\nfrom activesurf.trajectory import Trajectory\n"
        f"d = draw(plt.figure().add_subplot(projection='3d'), Trajectory({reference!r}), {FRAME})\n"
        "np.savez(sys.argv[1], **{f'tri{c}': v['triangles'] for c, v in d.items()},"
        " **{f'rgba{c}': v['colour'] for c, v in d.items()})\n")
    drawn_file = os.path.join(tmp, "drawn.npz")
    probe_run = subprocess.run([sys.executable, "-c", probe, drawn_file], capture_output=True, text=True, env=env,
                               cwd=elsewhere)
    if probe_run.returncode != 0:
        print(probe_run.stderr)
    drawn = np.load(drawn_file) if probe_run.returncode == 0 else {}
    checks["the triangles drawn are the file's limit surfaces (corner by corner)"] = probe_run.returncode == 0 and all(
        np.allclose(drawn[f"tri{c}"], corners(c)) for c in SURFACE)
    colours = [tuple(drawn[f"rgba{c}"][0]) for c in SURFACE] if probe_run.returncode == 0 else []
    checks["without a field every cell has one colour of its own"] = probe_run.returncode == 0 and all(
        np.all(drawn[f"rgba{c}"] == drawn[f"rgba{c}"][0]) for c in SURFACE) and len(set(colours)) == len(SURFACE)

    # Time series: frames 0, 2, 4 (every second, and the last), each column read back.
    names = ["time", "cells", "steps", "pressure:0", "pressure:1", "contact_fraction", "pressure_rate"]
    listed = subprocess.run([command, "series", ",".join(names), reference, "--every", "2", "--csv", "s.csv"],
                            capture_output=True, text=True, env=env, cwd=elsewhere)
    rows = []
    if listed.returncode == 0:
        with open(os.path.join(elsewhere, "s.csv")) as f:
            rows = list(csv.DictReader(f))
    checks["series writes one CSV row per frame asked (0, 2, 4) with run, frame and the observables"] = (
        [r.get("frame") for r in rows] == ["0", "2", "4"] and all(r["run"] == reference for r in rows))

    def matches(row, k):
        want = series_rows(k)
        return all((row[n] == "") if want[n] is None else (row[n] != "" and abs(float(row[n]) - want[n]) < 1e-12)
                   for n in names)
    checks["series' values are the file's at each frame (undefined ones empty)"] = len(rows) == 3 and all(
        matches(r, int(r["frame"])) for r in rows)
    header = open(os.path.join(elsewhere, "s.csv")).readline().strip().split(",") if listed.returncode == 0 else []
    checks["series' CSV has one time column, though time was also named"] = header.count("time") == 1
    nowhere = subprocess.run([command, "series", "sheet_ratio", reference], capture_output=True, text=True, env=env,
                             cwd=elsewhere)
    checks["series names an observable undefined in every frame, with the reason, on stderr"] = (
        nowhere.returncode == 0 and "sheet_ratio is undefined in every frame: the sheet observables need a scenario with adhesion" in nowhere.stderr)
    unknown = subprocess.run([command, "series", "presure", reference], capture_output=True, text=True, env=env,
                             cwd=elsewhere)
    checks["series refuses an unknown observable in one line, exit 1"] = (
        unknown.returncode == 1 and "unknown observable 'presure'" in unknown.stderr)

    # Without installing: the source folder on PYTHONPATH.
    plain = subprocess.run([sys.executable, "-m", "activesurf", "snapshot", reference, "--frame", str(FRAME),
                            "--field", "pressure", "--png", "q.png"], capture_output=True, text=True,
                           env={**os.environ, "PYTHONPATH": postproc, "PYTHONDONTWRITEBYTECODE": "1"}, cwd=elsewhere)
    checks["python3 -m activesurf with the source on PYTHONPATH prints the same"] = (
        plain.returncode == 0 and printed_cells(plain.stdout) == cells)
sys.exit(report(checks))
