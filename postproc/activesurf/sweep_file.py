"""The sweep file of activesurf-sweep (docs/user-guide.md, Sweeps), read into the list of runs.

    scenario: sheet_6x6.yaml          # relative to the sweep file
    set:                              # fixed overrides, keys as for activesurf-run --set
      time.end: 20
    vary:                             # every combination, in this order
      adhesion.depth: [0.8333, 1.6667, 3.3333]
    points:                           # keys that change together, each point with its name;
      - {name: l0.1, adhesion.width: 0.1, adhesion.r_min: 0.3}    # combined with the grid
      - {name: l0.04, adhesion.width: 0.04, adhesion.r_min: 0.12}
    seeds: [1, 2]                     # repeats: each combination once per seed ...
    seed_key: growth.seed             # ... set at this key (the default)
    observables: [time, pressure, sheet_ratio]   # summary.csv columns (activesurf.observables)
    ranks: 1                          # MPI ranks per run (mpirun -np N when > 1)

Values are passed to activesurf-run exactly as written here (0.8333 stays 0.8333), so the
scenario's own validation judges them. Errors are one line, `FILE: key: message`, like the
scenario's."""
import difflib
import hashlib
import itertools
import os
import re

import yaml

from activesurf import observables

KEYS = ["scenario", "set", "vary", "points", "seeds", "seed_key", "observables", "ranks"]
DEFAULT_OBSERVABLES = ["time", "cells", "contact_fraction", "pressure", "reduced_volume", "largest_centre_distance"]


class SweepError(ValueError):
    """A sweep file that cannot be run; the message is the one line to print."""


class Run:
    """One run of the sweep: its name (the file stem in the output folder), the varied values
    (key -> text), and the --set assignments that make it."""

    def __init__(self, name, varied, assignments):
        self.name, self.varied, self.assignments = name, varied, assignments


class Sweep:
    def __init__(self, path, scenario, scenario_digest, runs, varied_keys, observable_names, ranks):
        self.path, self.scenario, self.scenario_digest = path, scenario, scenario_digest
        self.runs, self.varied_keys, self.observables, self.ranks = runs, varied_keys, observable_names, ranks


def _fail(path, key, message):
    raise SweepError(f"{path}: {key}: {message}" if key else f"{path}: {message}")


def _text(path, key, node):
    """A value as activesurf-run --set takes it: a scalar's text as written, a list in flow style."""
    if isinstance(node, yaml.ScalarNode):
        if node.tag.endswith(":null"):
            _fail(path, key, "expected a value, got nothing")
        return node.value
    if isinstance(node, yaml.SequenceNode) and all(isinstance(n, yaml.ScalarNode) for n in node.value):
        return "[" + ", ".join(n.value for n in node.value) + "]"
    _fail(path, key, "expected a value or a list of values (keys as for --set, e.g. integrator.relative_tolerance)")


def _mapping(path, key, node):
    """[(key text, value node)] of a mapping node; duplicate keys refused (YAML keys are unique)."""
    if not isinstance(node, yaml.MappingNode):
        _fail(path, key, "expected a mapping of keys to values")
    seen, out = set(), []
    for k, v in node.value:
        if not isinstance(k, yaml.ScalarNode) or k.value in ("", "~", "null"):
            _fail(path, key, f"a key at line {k.start_mark.line + 1} is not a name")
        name = f"{key}.{k.value}" if key else k.value
        if k.value in seen:
            _fail(path, name, f"given twice (line {k.start_mark.line + 1}); keys must be unique")
        seen.add(k.value)
        out.append((k.value, v))
    return out


def _list(path, key, node):
    if not isinstance(node, yaml.SequenceNode):
        _fail(path, key, "expected a list")
    if not node.value:
        _fail(path, key, "the list is empty")
    return node.value


def _integer(path, key, node, smallest):
    text = node.value if isinstance(node, yaml.ScalarNode) else None
    if text is None or not re.fullmatch(r"[+-]?\d+", text):
        _fail(path, key, f"expected a whole number, got '{text if text is not None else 'a ' + node.id}'")
    value = int(text)
    if value < smallest:
        _fail(path, key, f"must be >= {smallest}, got {value}")
    return value


def _file_part(text):
    """A value's text as part of a file name: no separators, brackets or spaces."""
    return re.sub(r"[^A-Za-z0-9.+-]+", "_", text.replace(", ", ",").replace(",", "_")).strip("_") or "empty"


def run_names(varied_keys, combinations):
    """'<key>=<value>' joined by '_' for each combination; a key by its last part unless two
    varied keys share it (then in full)."""
    last = [k.split(".")[-1] for k in varied_keys]
    short = [s if last.count(s) == 1 else k for s, k in zip(last, varied_keys)]
    return ["_".join(f"{s}={_file_part(v)}" for s, v in zip(short, combo)) for combo in combinations]


def read(path):
    """The Sweep of sweep file `path`; SweepError (one line naming the key) when it cannot run."""
    try:
        with open(path) as f:
            text = f.read()
    except OSError as e:
        raise SweepError(f"{path}: cannot open file ({e.strerror})")
    try:
        root = yaml.compose(text)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark else ""
        raise SweepError(f"{path}: malformed YAML{where}: {getattr(e, 'problem', None) or e}")
    if root is None:
        _fail(path, None, "the file is empty")
    entries = dict(_mapping(path, "", root))
    for key in entries:
        if key not in KEYS:
            near = difflib.get_close_matches(key, KEYS, n=1)
            _fail(path, key, "unknown key" + (f" (did you mean '{near[0]}'?)" if near else f" (known: {', '.join(KEYS)})"))
    if "scenario" not in entries:
        _fail(path, "scenario", "required value is missing")
    scenario_name = _text(path, "scenario", entries["scenario"])
    scenario = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(path)), scenario_name))
    try:
        with open(scenario, "rb") as f:
            digest = hashlib.sha256(f.read()).hexdigest()
    except OSError as e:
        _fail(path, "scenario", f"cannot open {scenario} ({e.strerror})")

    fixed = [f"{k}={_text(path, 'set.' + k, v)}" for k, v in _mapping(path, "set", entries["set"])] if "set" in entries else []
    varied_keys, value_lists = [], []
    if "vary" in entries:
        for k, v in _mapping(path, "vary", entries["vary"]):
            varied_keys.append(k)
            value_lists.append([_text(path, f"vary.{k}[{i}]", n) for i, n in enumerate(_list(path, f"vary.{k}", v))])
            if len(set(value_lists[-1])) != len(value_lists[-1]):
                _fail(path, f"vary.{k}", "a value is given twice")
    if "points" in entries:
        point_names, point_sets, point_keys = [], [], None
        for i, node in enumerate(_list(path, "points", entries["points"])):
            items = _mapping(path, f"points[{i}]", node)
            named = dict(items)
            if "name" not in named:
                _fail(path, f"points[{i}].name", "required value is missing (the point's part of the run names)")
            name = _text(path, f"points[{i}].name", named["name"])
            if _file_part(name) != name:
                _fail(path, f"points[{i}].name", f"'{name}' is not usable in a file name (letters, digits, . + - only)")
            keys = [k for k, _ in items if k != "name"]
            if not keys:
                _fail(path, f"points[{i}]", "sets no key besides its name")
            if point_keys is not None and sorted(keys) != sorted(point_keys):
                _fail(path, f"points[{i}]", "must set the same keys as points[0] (" + ", ".join(point_keys) + ")")
            point_keys = keys
            point_names.append(name)
            point_sets.append([f"{k}={_text(path, f'points[{i}].{k}', v)}" for k, v in items if k != "name"])
        if len(set(point_names)) != len(point_names):
            _fail(path, "points", "two points have the same name")
        for k in point_keys:
            if k in varied_keys:
                _fail(path, f"points[0].{k}", "is in vary: too; give it in one place")
    if "seed_key" in entries and "seeds" not in entries:
        _fail(path, "seed_key", "given without 'seeds'")
    if "seeds" in entries:
        seed_key = _text(path, "seed_key", entries["seed_key"]) if "seed_key" in entries else "growth.seed"
        if seed_key in varied_keys:
            _fail(path, "seed_key", f"'{seed_key}' is varied already")
        seeds = [str(_integer(path, f"seeds[{i}]", n, 0)) for i, n in enumerate(_list(path, "seeds", entries["seeds"]))]
        if len(set(seeds)) != len(seeds):
            _fail(path, "seeds", "a seed is given twice")
        varied_keys.append(seed_key)
        value_lists.append(seeds)
    for k in varied_keys + (point_keys if "points" in entries else []):
        if any(a.split("=", 1)[0] == k for a in fixed):
            _fail(path, f"set.{k}", "is varied too; give it in one place")

    names = DEFAULT_OBSERVABLES
    if "observables" in entries:
        names = [_text(path, f"observables[{i}]", n) for i, n in enumerate(_list(path, "observables", entries["observables"]))]
        for i, name in enumerate(names):
            why = observables.check_name(name)
            if why:
                _fail(path, f"observables[{i}]", why)
    ranks = _integer(path, "ranks", entries["ranks"], 1) if "ranks" in entries else 1

    combinations = list(itertools.product(*value_lists))
    stem = os.path.splitext(os.path.basename(scenario))[0]
    names_of_runs = run_names(varied_keys, combinations) if varied_keys else [stem]
    if len(set(names_of_runs)) != len(names_of_runs):
        _fail(path, "vary", "two values give the same run name (they differ only in characters a file name drops)")
    runs = [Run(n, dict(zip(varied_keys, combo)), fixed + [f"{k}={v}" for k, v in zip(varied_keys, combo)])
            for n, combo in zip(names_of_runs, combinations)]
    if "points" in entries:
        # Each point with the whole grid: the point's name first in the run's name.
        runs = [Run(p if not varied_keys else f"{p}_{r.name}", {"point": p, **r.varied},
                    fixed + sets + r.assignments[len(fixed):])
                for p, sets in zip(point_names, point_sets) for r in runs]
        varied_keys = ["point"] + varied_keys
    return Sweep(os.path.abspath(path), scenario, digest, runs, varied_keys, names, ranks)
