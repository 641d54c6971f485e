"""activesurf-sweep: a parameter study, one activesurf-run process per point of a grid.

    activesurf-sweep SWEEP.yaml --output DIR [--jobs N] [--run-command PATH] [--check]

The sweep file (activesurf/sweep_file.py, docs/user-guide.md) names a scenario, fixed
overrides and a grid. Each run writes DIR/<name>.h5 and its log DIR/<name>.log; when it ends,
DIR/<name>.json records its settings, exit status and observables, and DIR/summary.csv gets
its row (rows in grid order; rewritten after every run). Every run is checked with
`activesurf-run --check` before the first one starts.

Resumable: a rerun skips the runs that ended (their record matches), recomputes only
observables it does not have, and continues a run that was interrupted (killed, the machine
stopped) from the last frame of its file: that file becomes DIR/<name>.part<k>.h5 and the run
goes on into DIR/<name>.h5 (activesurf-run --restart). A run whose record was made with other
settings (sweep file or scenario changed) is refused, never silently mixed in.

Exit codes: 0 every run ended with exit 0; 1 bad sweep file, or a run refused by --check;
2 bad command line; 3 some run ended otherwise (its row says how) or was interrupted.
"""
import argparse
import csv
import fcntl
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import h5py

from activesurf import observables, sweep_file
from activesurf.trajectory import Trajectory

PROGRAM = "activesurf-sweep"


class OneLineParser(argparse.ArgumentParser):
    """Command-line errors as one line and exit code 2, like the C++ drivers."""

    def error(self, message):
        self.exit(2, f"{PROGRAM}: {message} (see --help)\n")


def positive_integer(text):
    if not text.isdigit() or int(text) < 1:
        raise argparse.ArgumentTypeError(f"expected a whole number >= 1, got '{text}'")
    return int(text)


def frames_in(path):
    """Complete frames of a trajectory file; 0 when it has none or cannot be read."""
    try:
        with h5py.File(path, "r", swmr=True) as f:
            return len(f["time"]) if "time" in f and "cells" in f else 0
    except (OSError, KeyError):
        return 0


class Output:
    """The files of one sweep in its folder."""

    def __init__(self, folder):
        self.folder = folder

    def path(self, run, kind):
        return os.path.join(self.folder, f"{run.name}.{kind}")

    def parts(self, run):
        """The earlier files of an interrupted run, in order: <name>.part1.h5, part2, ..."""
        out = []
        while os.path.exists(self.path(run, f"part{len(out) + 1}.h5")):
            out.append(self.path(run, f"part{len(out) + 1}.h5"))
        return out

    def record(self, run):
        try:
            with open(self.path(run, "json")) as f:
                return json.load(f)
        except FileNotFoundError:
            return None
        except (OSError, ValueError) as e:
            raise sweep_file.SweepError(f"{self.path(run, 'json')}: unreadable run record ({e}); remove it to rerun the run")

    def write_record(self, run, record):
        tmp = self.path(run, "json.tmp")
        with open(tmp, "w") as f:
            json.dump(record, f, indent=1)
        os.replace(tmp, self.path(run, "json"))


def settings(sweep, run):
    """What decides a run's result: a record with other settings is not this run's."""
    return {"scenario": sweep.scenario, "scenario_sha256": sweep.scenario_digest, "set": run.assignments}


def check_runs(sweep, runs, out, run_command):
    """activesurf-run --check on every run to come; SweepError naming the run on the first refusal."""
    for run in runs:
        cmd = [run_command, sweep.scenario, "--check", "--force", "--output", out.path(run, "h5")]
        for a in run.assignments:
            cmd += ["--set", a]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            why = (r.stderr.strip().splitlines() or [f"exit {r.returncode}"])[-1]
            raise sweep_file.SweepError(f"{sweep.path}: run {run.name}: {why}")


def keep_sidecar(xdmf, part):
    """The XDMF sidecar of a file renamed to `part` (an interrupted run's), pointing at it."""
    if not os.path.exists(xdmf):
        return
    with open(xdmf) as f:
        text = f.read()
    old_name = os.path.basename(xdmf)[: -len(".xdmf")] + ".h5:"
    with open(part[: -len(".h5")] + ".xdmf", "w") as f:
        f.write(text.replace(">" + old_name, ">" + os.path.basename(part) + ":"))
    os.remove(xdmf)


def command_for(sweep, run, out, run_command, mpirun):
    """The run's command line, and the file it continues from (None for a fresh start)."""
    h5 = out.path(run, "h5")
    parts = out.parts(run)
    if os.path.exists(h5):
        if frames_in(h5) > 0:
            parts.append(out.path(run, f"part{len(parts) + 1}.h5"))
            os.replace(h5, parts[-1])
            keep_sidecar(out.path(run, "xdmf"), parts[-1])
        else:
            os.remove(h5)  # started, but no frame was completed: nothing to keep
    cmd = ([mpirun, "-np", str(sweep.ranks)] if sweep.ranks > 1 else []) + [run_command, sweep.scenario]
    for a in run.assignments:
        cmd += ["--set", a]
    cmd += ["--output", h5, "--force"]
    restart = next((p for p in reversed(parts) if frames_in(p) > 0), None)
    if restart:
        cmd += ["--restart", restart]
    return cmd, restart


def last_message(log_path, program):
    """The last line the run wrote to stderr ('PROGRAM: why'), for a failed run's row."""
    prefix = os.path.basename(program) + ": "
    try:
        with open(log_path) as f:
            lines = [l.strip() for l in f if l.startswith(prefix)]
    except OSError:
        return ""
    return lines[-1][len(prefix):] if lines else ""


def compute_observables(out, run, names):
    """The observables of the run's last frame ({} when it wrote none); a value that cannot be
    computed (e.g. sheet_ratio of a doublet) is recorded as its reason."""
    h5 = out.path(run, "h5")
    if frames_in(h5) == 0:
        return {}
    tr = Trajectory(h5)
    parts = [p for p in out.parts(run) if frames_in(p) > 0]
    origin = Trajectory(parts[0]) if parts else None
    values = {}
    for name in names:
        try:
            values.update(observables.last_frame(tr, [name], origin))
        except ValueError as e:
            values[name] = f"n/a: {e}"
    return values


def write_summary(sweep, out, records):
    tmp = os.path.join(out.folder, "summary.csv.tmp")
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["name"] + sweep.varied_keys + ["exit", "message"] + sweep.observables)
        for run in sweep.runs:
            r = records.get(run.name)
            if r is None:
                continue
            w.writerow([run.name] + [run.varied[k] for k in sweep.varied_keys] + [r["exit"], r["message"]] +
                       [r["observables"].get(n, "") for n in sweep.observables])
    os.replace(tmp, os.path.join(out.folder, "summary.csv"))


def describe(record):
    obs = record["observables"]
    t = f", t = {obs['time']:.6g}" if isinstance(obs.get("time"), float) else ""
    status = "exit 0" if record["exit"] == 0 else f"exit {record['exit']}: {record['message']}"
    return status + t


def progress(sweep, run):
    """'[k/N] name:', the start of every line the sweep prints about a run."""
    return f"[{sweep.runs.index(run) + 1}/{len(sweep.runs)}] {run.name}:"


class Stop(Exception):
    pass


def run_all(sweep, out, pending, records, run_command, mpirun, jobs, lock_fd):
    """Runs `pending` (--jobs at a time); returns the names of runs interrupted by a signal."""
    interrupted, running = [], {}
    queue = list(pending)

    def stop(signum, frame):
        raise Stop()

    old = {s: signal.signal(s, stop) for s in (signal.SIGTERM, signal.SIGINT)}
    try:
        while queue or running:
            while queue and len(running) < jobs:
                run = queue.pop(0)
                cmd, restart = command_for(sweep, run, out, run_command, mpirun)
                log = open(out.path(run, "log"), "a")
                log.write(f"# {time.strftime('%Y-%m-%d %H:%M:%S')} {' '.join(cmd)}\n")
                log.flush()
                # The lock goes with the run: a sweep started while it still writes is refused.
                proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, pass_fds=(lock_fd,))
                running[proc.pid] = (run, proc, log, time.monotonic())
                print(f"{progress(sweep, run)} " +
                      (f"continued from {os.path.basename(restart)}" if restart else "started"), flush=True)
            pid, status = os.wait()
            if pid not in running:
                continue
            run, proc, log, started = running.pop(pid)
            proc.returncode = os.waitstatus_to_exitcode(status)
            log.close()
            seconds = time.monotonic() - started
            if proc.returncode < 0:
                interrupted.append(run.name)
                print(f"{progress(sweep, run)} interrupted (signal {-proc.returncode}) after "
                      f"{seconds:.0f} s; a rerun continues it", flush=True)
                continue
            record = dict(settings(sweep, run), exit=proc.returncode,
                          message="" if proc.returncode == 0 else last_message(out.path(run, "log"), run_command),
                          observables=compute_observables(out, run, sweep.observables),
                          parts=[os.path.basename(p) for p in out.parts(run)], seconds=seconds)
            out.write_record(run, record)
            records[run.name] = record
            write_summary(sweep, out, records)
            print(f"{progress(sweep, run)} {describe(record)} ({seconds:.0f} s)", flush=True)
    except Stop:
        for run, proc, log, _ in running.values():
            proc.terminate()
        for run, proc, log, _ in running.values():
            proc.wait()
            log.close()
            interrupted.append(run.name)
        print(f"{PROGRAM}: stopped; {len(running)} run(s) interrupted, a rerun continues them", file=sys.stderr)
        raise
    finally:
        for s, handler in old.items():
            signal.signal(s, handler)
    return interrupted


def lock_folder(folder):
    """An exclusive lock on the folder for this sweep and the runs it starts (they inherit it)."""
    fd = os.open(os.path.join(folder, ".sweep.lock"), os.O_CREAT | os.O_RDWR, 0o644)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        raise sweep_file.SweepError(f"{folder}: in use by another {PROGRAM} (or runs it started)")
    return fd


def read_records(sweep, out):
    """({name: record} of the runs that ended, [runs to run]); SweepError for a record made
    with other settings."""
    records, pending = {}, []
    for run in sweep.runs:
        r = out.record(run)
        if r is not None and {k: r.get(k) for k in ("scenario", "scenario_sha256", "set")} != settings(sweep, run):
            raise sweep_file.SweepError(
                f"{out.path(run, 'json')}: made with other settings (the sweep file or the scenario changed); "
                "use another --output, or remove the run's files to rerun it")
        if r is None:
            pending.append(run)
        else:
            records[run.name] = r
    return records, pending


def main(argv=None):
    ap = OneLineParser(prog=PROGRAM, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweep", help="the sweep file (YAML)")
    ap.add_argument("--output", required=True, help="folder for the runs' files and summary.csv (created)")
    ap.add_argument("--jobs", type=positive_integer, default=1, help="runs at once (default 1)")
    ap.add_argument("--run-command", default=os.environ.get("ACTIVESURF_RUN", "activesurf-run"),
                    help="the activesurf-run to use (default: $ACTIVESURF_RUN, else activesurf-run on PATH)")
    ap.add_argument("--mpirun", default="mpirun", help="MPI launcher for runs with ranks > 1 (default mpirun)")
    ap.add_argument("--check", action="store_true",
                    help="check the sweep file and every run to come (activesurf-run --check), list them, run none")
    args = ap.parse_args(argv)
    if not args.output:
        ap.error("--output: a folder name must not be empty")
    run_command = shutil.which(args.run_command)
    if run_command is None:
        ap.error(f"--run-command: cannot find '{args.run_command}'")
    try:
        sweep = sweep_file.read(args.sweep)
        if sweep.ranks > 1 and shutil.which(args.mpirun) is None:
            ap.error(f"--mpirun: cannot find '{args.mpirun}' (the sweep file asks for ranks: {sweep.ranks})")
        if os.path.exists(args.output) and not os.path.isdir(args.output):
            raise sweep_file.SweepError(f"{args.output}: exists and is not a folder (--output)")
        if args.check and not os.path.exists(args.output):
            # Nothing is created by a check: the runs' output paths are checked in a scratch folder.
            scratch = tempfile.TemporaryDirectory()
            out, lock_fd = Output(scratch.name), None
        else:
            os.makedirs(args.output, exist_ok=True)
            out, lock_fd = Output(args.output), lock_folder(args.output)
        records, pending = read_records(sweep, out)
        check_runs(sweep, pending, out, run_command)
        if args.check:
            for run in sweep.runs:
                state = "done earlier" if run.name in records else "to run"
                print(f"{progress(sweep, run)} {state}: {' '.join('--set ' + a for a in run.assignments)}")
            print(f"{PROGRAM}: ok, {len(pending)} of {len(sweep.runs)} runs to run")
            return 0
    except sweep_file.SweepError as e:
        print(f"{PROGRAM}: {e}", file=sys.stderr)
        return 1
    except OSError as e:
        print(f"{PROGRAM}: {e.filename or args.output}: {e.strerror}", file=sys.stderr)
        return 1

    for run in sweep.runs:
        r = records.get(run.name)
        if r is None:
            continue
        missing = [n for n in sweep.observables if n not in r["observables"]]
        if missing and frames_in(out.path(run, "h5")) > 0:
            r["observables"].update(compute_observables(out, run, missing))
            out.write_record(run, r)
        print(f"{progress(sweep, run)} done earlier, {describe(r)}", flush=True)
    write_summary(sweep, out, records)
    try:
        interrupted = run_all(sweep, out, pending, records, run_command, args.mpirun, args.jobs, lock_fd)
    except Stop:
        return 3
    failed = [n for n, r in records.items() if r["exit"] != 0]
    print(f"{PROGRAM}: {len(records)} of {len(sweep.runs)} runs ended ({len(failed)} with exit != 0), "
          f"{len(interrupted)} interrupted; {os.path.join(args.output, 'summary.csv')}")
    return 0 if not failed and not interrupted else 3


if __name__ == "__main__":
    sys.exit(main())
