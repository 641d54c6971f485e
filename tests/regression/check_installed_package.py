#!/usr/bin/env python3
"""The installed package from the outside, as a user of it sees it: `cmake --install` into an
empty prefix; the installed drivers' --version and --help; examples/custom_term configured from
a clean folder with only the prefix on CMAKE_PREFIX_PATH, built, and run:
  * its term's exact Jacobian against finite differences (check-external-pressure);
  * a cell in a medium at pressure p follows the same flow as without the medium, with its
    pressure higher by p at every frame (the term's prediction: only P - p enters the forces);
  * activesurf-run, which does not know the term, refuses the scenario naming the key.

Usage: check_installed_package.py CMAKE BUILD_DIR SOURCE_DIR POSTPROC_DIR
"""
import csv
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import report  # noqa: E402

cmake, build_dir, source_dir, postproc = sys.argv[1:5]
sys.path.insert(0, postproc)
from activesurf.trajectory import Trajectory  # noqa: E402

MEDIUM = 0.5  # the example scenario's external pressure


def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, timeout=900, **kw)


def must(result, what):
    if result.returncode != 0:
        sys.exit(f"{what} failed ({result.returncode}):\n{result.stdout[-3000:]}\n{result.stderr[-3000:]}")
    return result


checks = {}
with tempfile.TemporaryDirectory() as tmp:
    prefix = os.path.join(tmp, "prefix")
    must(run([cmake, "--install", build_dir, "--prefix", prefix]), "cmake --install")
    run_driver = os.path.join(prefix, "bin", "activesurf-run")
    checks["the drivers, the package configuration and the headers are installed"] = all(
        os.path.exists(os.path.join(prefix, p)) for p in
        ["bin/activesurf-run", "bin/activesurf-flow", "bin/activesurf-geometry", "bin/activesurf-workprecision",
         "include/activesurf/version.hpp", "include/activesurf/model/invariant_chain.hpp"]) and any(
        f == "activesurfConfig.cmake" for _, _, files in os.walk(prefix) for f in files)

    # The installed driver runs with the BLAS the build tree's does (the serial OpenBLAS is
    # found through the installed program's runpath, not the system's alternative).
    version = run([run_driver, "--version"])
    built = run([os.path.join(build_dir, "drivers", "activesurf-run"), "--version"])
    checks["installed activesurf-run --version names the version and the BLAS the build uses"] = (
        version.returncode == 0 and re.match(r"activesurf-run \d+\.\d+\.\d+\n", version.stdout) is not None
        and version.stdout.splitlines()[1] == built.stdout.splitlines()[1])
    helps = [run([os.path.join(prefix, "bin", d), "--help"]) for d in
             ["activesurf-run", "activesurf-flow", "activesurf-geometry", "activesurf-workprecision"]]
    checks["every installed driver's --help works"] = all(h.returncode == 0 and "Usage" in h.stdout for h in helps)

    # The example, from a clean folder, knowing only the prefix.
    example = os.path.join(source_dir, "examples", "custom_term")
    example_build = os.path.join(tmp, "example-build")
    env = {k: v for k, v in os.environ.items() if k not in ("CMAKE_PREFIX_PATH", "activesurf_DIR")}
    launcher = ["-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"] if run(["which", "ccache"]).returncode == 0 else []
    # The build's own compiler and linker flags (a sanitizer build's -fsanitize, say) go to the
    # example too: its objects link against the library's.
    cache = open(os.path.join(build_dir, "CMakeCache.txt")).read()
    flags = [f"-D{k}={m.group(1)}" for k in ("CMAKE_CXX_FLAGS", "CMAKE_EXE_LINKER_FLAGS")
             for m in [re.search(rf"^{k}:\w+=(.*)$", cache, re.M)] if m and m.group(1)]
    must(run([cmake, "-S", example, "-B", example_build, "-DCMAKE_PREFIX_PATH=" + prefix] + launcher + flags,
             env=env),
         "configuring examples/custom_term")
    must(run([cmake, "--build", example_build, "-j2"], env=env), "building examples/custom_term")
    jac = run([os.path.join(example_build, "check-external-pressure")])
    print(jac.stdout.strip())
    checks["the example term's Jacobian equals finite differences, and its residual is p dV/dX"] = jac.returncode == 0

    scenario = os.path.join(example, "cell_in_medium.yaml")
    with_term = os.path.join(tmp, "with.h5")
    without_term = os.path.join(tmp, "without.h5")
    a = run([os.path.join(example_build, "cell-in-medium"), scenario, "--output", with_term])
    b = run([run_driver, scenario, "--output", without_term, "--set", f"terms.0.pressure={MEDIUM}"])
    checks["activesurf-run refuses the unknown term, naming the key"] = (
        b.returncode == 1 and "terms[0].type" in b.stderr and "unknown term type 'external_pressure'" in b.stderr)
    # Without the medium: the same scenario with the term's pressure 0 (a term that adds nothing).
    c = run([os.path.join(example_build, "cell-in-medium"), scenario, "--output", without_term,
             "--set", "terms.0.pressure=0"])
    ok = a.returncode == 0 and c.returncode == 0
    checks["the example program runs its scenario"] = ok
    if not ok:
        print(a.stderr, c.stderr)
    else:
        tw, tn = Trajectory(with_term), Trajectory(without_term)
        cw, cn = tw.cells[0], tn.cells[0]
        moved = np.abs(cn["positions"][-1] - cn["positions"][0]).max()
        shape_gap = np.abs(cw["positions"] - cn["positions"]).max()
        pressure_gap = np.abs(cw["pressure"] - cn["pressure"] - MEDIUM).max()
        print(f"flow: the cell moved up to {moved:.3g}; with and without the medium its control points differ by "
              f"{shape_gap:.2g}, its pressure by p + {pressure_gap:.2g}")
        checks["the cell flowed (the comparison is not of two resting states)"] = moved > 1e-2
        checks["with the medium the cell follows the same flow"] = len(tw.time) == len(tn.time) and shape_gap < 1e-5
        checks["with the medium the cell's pressure is higher by p at every frame"] = pressure_gap < 1e-5

    # The installed activesurf-sweep: the package beside it, the installed activesurf-run by
    # default, and one's own program with --run-command (the medium's pressure varied).
    sweep_file = os.path.join(tmp, "medium.yaml")
    with open(sweep_file, "w") as f:
        f.write(f"scenario: {scenario}\nvary: {{terms.0.pressure: [0, {MEDIUM}]}}\nobservables: [time, pressure]\n")
    sweep = os.path.join(prefix, "bin", "activesurf-sweep")
    default = run([sweep, sweep_file, "--output", os.path.join(tmp, "sweep-default")])
    checks["the installed activesurf-sweep checks its runs with the installed activesurf-run"] = (
        default.returncode == 1 and "activesurf-run: " in default.stderr and "terms[0].type" in default.stderr)
    own = run([sweep, sweep_file, "--output", os.path.join(tmp, "sweep-own"),
               "--run-command", os.path.join(example_build, "cell-in-medium")])
    rows = list(csv.DictReader(open(os.path.join(tmp, "sweep-own", "summary.csv")))) if own.returncode == 0 else []
    checks["the installed activesurf-sweep runs one's own program: the pressure rises by the medium's"] = (
        len(rows) == 2 and abs(float(rows[1]["pressure"]) - float(rows[0]["pressure"]) - MEDIUM) < 1e-5)
    if own.returncode != 0:
        print(own.stdout, own.stderr)
sys.exit(report(checks))
