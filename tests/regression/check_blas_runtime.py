#!/usr/bin/env python3
"""The BLAS that activesurf-run runs, from the outside: --version and the run summary name it;
one BLAS thread unless OPENBLAS_NUM_THREADS asks otherwise; out of memory ends at once with
one line, both with the build's BLAS and with the multi-threaded OpenBLAS put in its place
through the environment (LD_PRELOAD; skipped, with the reason, where it is not installed).

Usage: check_blas_runtime.py DRIVER BLAS_CHOICE LIBDIR HANGING_DGEMM
  BLAS_CHOICE    the build's ACTIVESURF_BLAS (openblas-serial: the pinned serial build)
  LIBDIR         the multiarch library folder holding openblas-serial/ and openblas-pthread/
  HANGING_DGEMM  a library whose dgemm_ never returns (a BLAS waiting for memory forever)
"""
import os
import re
import resource
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import SANITIZED, report  # noqa: E402

GOOD = """time: {end: 0.5, output_interval: 0.25}
integrator: {method: ida}
cells:
  - {semi_axes: [1.3, 0.877, 0.877], level: 1, tension: 1.0, viscosity: 1.0, friction: 0.3}
"""

MiB = 1 << 20


def run(driver, args, env=None, address_space=None, timeout=120):
    environment = {k: v for k, v in os.environ.items() if k not in ("OPENBLAS_NUM_THREADS", "LD_PRELOAD")}
    environment.update(env or {})
    limit = None if address_space is None else (lambda: resource.setrlimit(resource.RLIMIT_AS, (address_space,) * 2))
    return subprocess.run([driver] + args, capture_output=True, text=True, env=environment, preexec_fn=limit,
                          timeout=timeout)


def blas_line(text):
    lines = [line for line in text.splitlines() if line.startswith("BLAS: ")]
    return lines[0] if len(lines) == 1 else None


def threads_of(line):
    m = re.search(r", (\d+) threads?\b", line or "")
    return int(m.group(1)) if m else None


def threads_during_run(driver, scenario, output, env):
    """The threads of a running simulation, read once its first frames are written."""
    environment = {**os.environ, **env}
    environment.pop("OPENBLAS_NUM_THREADS", None)
    p = subprocess.Popen([driver, scenario, "--set", "time.end=1000", "--output", output], env=environment,
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.time() + 60
        while time.time() < deadline and not (os.path.exists(output) and os.path.getsize(output) > 0):
            time.sleep(0.05)
        time.sleep(0.2)
        with open(f"/proc/{p.pid}/status") as f:
            return int(next(line for line in f if line.startswith("Threads:")).split()[1])
    finally:
        p.kill()
        p.wait()


def main():
    driver, choice, libdir, hanging = sys.argv[1:5]
    pthread_dir = os.path.join(libdir, "openblas-pthread")
    pthread = {"LD_PRELOAD": ":".join(os.path.join(pthread_dir, f) for f in
                                      ("libblas.so.3", "liblapack.so.3", "libopenblas.so.0"))}
    have_pthread = all(os.path.exists(p) for p in pthread["LD_PRELOAD"].split(":"))

    checks = {}
    with tempfile.TemporaryDirectory() as tmp:
        good = os.path.join(tmp, "good.yaml")
        with open(good, "w") as f:
            f.write(GOOD)

        r = run(driver, ["--version"])
        own = blas_line(r.stdout)
        checks["--version names the program and one BLAS"] = (
            r.returncode == 0 and r.stdout.startswith("activesurf-run ") and own is not None)
        if choice == "openblas-serial":
            # The machine's alternatives may point elsewhere (the pthread build on a fresh
            # Debian): the pinned build must win anyway.
            checks["the pinned serial OpenBLAS is the one that runs"] = (
                own is not None and "serial build, 1 thread" in own
                and f" from {os.path.join(libdir, 'openblas-serial')}/" in own)
            r = run(driver, ["--version"], env={"OPENBLAS_NUM_THREADS": "2"})
            checks["a thread count the serial build cannot give is said"] = (
                "1 thread (OPENBLAS_NUM_THREADS=2 cannot be honoured by this build)" in (blas_line(r.stdout) or ""))
        else:
            print(f"skipped: the pinned serial OpenBLAS (this build uses ACTIVESURF_BLAS={choice})")

        out = os.path.join(tmp, "run.h5")
        r = run(driver, [good, "--output", out])
        checks["the run summary names the same BLAS as --version"] = r.returncode == 0 and blas_line(r.stdout) == own

        r = run(driver, ["--version"], env={"OPENBLAS_NUM_THREADS": "two"})
        lines = r.stderr.strip().splitlines()
        checks["OPENBLAS_NUM_THREADS that is not a count: one line, exit 1"] = (
            r.returncode == 1 and len(lines) == 1 and "OPENBLAS_NUM_THREADS='two' is not a positive integer" in lines[0])

        if SANITIZED:
            print("skipped under sanitizers: the pthread OpenBLAS (a preloaded library must not come before "
                  "AddressSanitizer's)")
        elif have_pthread:
            r = run(driver, ["--version"], env=pthread)
            line = blas_line(r.stdout) or ""
            checks["pthread OpenBLAS through LD_PRELOAD: it runs, with one thread by default"] = (
                f" from {pthread_dir}/" in line and "pthreads build" in line and threads_of(line) == 1)
            checks["pthread OpenBLAS: no idle BLAS threads in a run (started again without them)"] = (
                threads_during_run(driver, good, os.path.join(tmp, "long.h5"), pthread) == 1)
            r = run(driver, ["--version"], env={**pthread, "OPENBLAS_NUM_THREADS": "2"})
            checks["pthread OpenBLAS: OPENBLAS_NUM_THREADS=2 gives two threads"] = threads_of(blas_line(r.stdout)) == 2
        else:
            print(f"skipped: the multi-threaded OpenBLAS ({pthread_dir} is not installed)")

        # Out of memory, under an address-space limit: (a) below the BLAS's own work buffer
        # (128 MiB a thread), (b) room for the buffer, not for a level-4 cell's set-up. OpenBLAS
        # 0.3.21 retries a buffer it cannot map forever: a regression spins into the timeout.
        if SANITIZED:
            print("skipped under sanitizers: out of memory (an address-space limit stops AddressSanitizer itself) "
                  "and the watchdog (a preloaded library must not come before AddressSanitizer's)")
            return report(checks)
        # A BLAS whose first call never returns (one whose buffer is larger than the room tried):
        # the watchdog ends the run after its 30 s with one line (a hang runs into run()'s timeout).
        r = run(driver, ["--version"], env={"LD_PRELOAD": hanging})
        lines = r.stderr.strip().splitlines()
        checks["a first BLAS call that never returns: the watchdog's one line, exit 1"] = (
            r.returncode == 1 and len(lines) == 1 and "the BLAS did not get its work buffers in 30 s" in lines[0])

        builds = [("the build's BLAS", {})]
        if have_pthread:
            builds += [("pthread OpenBLAS", pthread), ("pthread OpenBLAS, 2 threads", {**pthread, "OPENBLAS_NUM_THREADS": "2"})]
        for name, env in builds:
            for limit, before_buffer in ((200 * MiB, True), (400 * MiB, False)):
                starved = os.path.join(tmp, "starved.h5")
                r = run(driver, [good, "--set", "cells.0.level=4", "--output", starved], env=env, address_space=limit)
                lines = r.stderr.strip().splitlines()
                # (b) fails in our set-up (exit 1) or in UMFPACK's (a solver failure, exit 3).
                blas = len(lines) == 1 and "no room for the BLAS work buffer" in lines[0]
                checks[f"out of memory ({'before' if before_buffer else 'after'} the BLAS buffer), {name}: "
                       "one line at once, no file"] = (
                    r.returncode in ((1,) if before_buffer else (1, 3)) and len(lines) == 1
                    and "out of memory" in lines[0] and blas == before_buffer and not os.path.exists(starved))
    return report(checks)


if __name__ == "__main__":
    sys.exit(main())
