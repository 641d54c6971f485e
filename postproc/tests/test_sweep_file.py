"""The sweep file: grid expansion, run names, and one-line errors naming the key."""
import pytest

from activesurf import sweep_file


@pytest.fixture
def folder(tmp_path):
    (tmp_path / "cell.yaml").write_text("cells: []\n")
    return tmp_path


def read(folder, text):
    path = folder / "sweep.yaml"
    path.write_text(text)
    return sweep_file.read(str(path))


def test_every_combination_in_file_order_seeds_last(folder):
    s = read(folder, "scenario: cell.yaml\nset: {time.end: 2}\n"
                     "vary:\n  cells.0.tension: [1, 2.50]\n  adhesion.depth: [0.8333, 1.6667, 5]\nseeds: [3, 7]\n")
    assert s.varied_keys == ["cells.0.tension", "adhesion.depth", "growth.seed"]
    assert len(s.runs) == 2 * 3 * 2
    first, last = s.runs[0], s.runs[-1]
    # Values pass through as written (2.50 stays 2.50: the scenario's reader judges it).
    assert first.assignments == ["time.end=2", "cells.0.tension=1", "adhesion.depth=0.8333", "growth.seed=3"]
    assert last.assignments == ["time.end=2", "cells.0.tension=2.50", "adhesion.depth=5", "growth.seed=7"]
    assert first.name == "tension=1_depth=0.8333_seed=3"
    assert s.runs[1].name == "tension=1_depth=0.8333_seed=7"
    assert len({r.name for r in s.runs}) == len(s.runs)
    assert s.scenario == str(folder / "cell.yaml")


def test_names_use_the_full_key_when_last_parts_collide(folder):
    s = read(folder, "scenario: cell.yaml\nvary:\n  cells.0.tension: [1]\n  cells.1.tension: [2]\n"
                     "  cells.0.center: [[1, 0, 0]]\nseeds: [1]\nseed_key: perturbation.seed\n")
    assert s.runs[0].name == "cells.0.tension=1_cells.1.tension=2_center=1_0_0_seed=1"
    assert s.runs[0].assignments[2] == "cells.0.center=[1, 0, 0]"
    assert s.runs[0].assignments[3] == "perturbation.seed=1"


def test_without_a_grid_one_run_named_after_the_scenario(folder):
    s = read(folder, "scenario: cell.yaml\n")
    assert [r.name for r in s.runs] == ["cell"] and s.runs[0].assignments == []
    assert s.observables == sweep_file.DEFAULT_OBSERVABLES and s.ranks == 1


@pytest.mark.parametrize("text, message", [
    ("scenario: cell.yaml\nvarry: {a.b: [1]}\n", "varry: unknown key (did you mean 'vary'?)"),
    ("scenario: cell.yaml\nvary: {a.b: [1], a.b: [2]}\n", "vary.a.b: given twice"),
    ("scenario: cell.yaml\nscenario: cell.yaml\n", "scenario: given twice"),
    ("vary: {a.b: [1]}\n", "scenario: required value is missing"),
    ("scenario: missing.yaml\n", "scenario: cannot open"),
    ("scenario: cell.yaml\nvary: {a.b: []}\n", "vary.a.b: the list is empty"),
    ("scenario: cell.yaml\nvary: {a.b: 1}\n", "vary.a.b: expected a list"),
    ("scenario: cell.yaml\nvary: {a.b: [1, 1]}\n", "vary.a.b: a value is given twice"),
    ("scenario: cell.yaml\nvary: {a.b: [{c: 1}]}\n", "vary.a.b[0]: expected a value or a list of values"),
    ("scenario: cell.yaml\nset: {a.b: }\n", "set.a.b: expected a value, got nothing"),
    ("scenario: cell.yaml\nset: {a.b: 1}\nvary: {a.b: [2]}\n", "set.a.b: is varied too"),
    ("scenario: cell.yaml\nseed_key: growth.seed\n", "seed_key: given without 'seeds'"),
    ("scenario: cell.yaml\nseeds: [1, x]\n", "seeds[1]: expected a whole number, got 'x'"),
    ("scenario: cell.yaml\nseeds: [-1]\n", "seeds[0]: must be >= 0, got -1"),
    ("scenario: cell.yaml\nseeds: [2, 2]\n", "seeds: a seed is given twice"),
    ("scenario: cell.yaml\nvary: {growth.seed: [1]}\nseeds: [1]\n", "seed_key: 'growth.seed' is varied already"),
    ("scenario: cell.yaml\nobservables: [pressure, presure]\n", "observables[1]: unknown observable 'presure'"),
    ("scenario: cell.yaml\nobservables: ['time:1']\n", "observables[0]: 'time:1': only"),
    ("scenario: cell.yaml\nranks: 0\n", "ranks: must be >= 1, got 0"),
    ("scenario: cell.yaml\nranks: 1.5\n", "ranks: expected a whole number, got '1.5'"),
    ("scenario: cell.yaml\nvary: {a.b: [x/y, x_y]}\n", "vary: two values give the same run name"),
    ("scenario: cell.yaml\nvary: [1\n", "malformed YAML at line 3: expected ',' or ']'"),
    ("", "the file is empty"),
    ("- 1\n", "expected a mapping of keys to values"),
])
def test_bad_sweep_files_one_line_naming_the_key(folder, text, message):
    with pytest.raises(sweep_file.SweepError) as e:
        read(folder, text)
    line = str(e.value)
    assert "\n" not in line and line.startswith(str(folder / "sweep.yaml") + ": ")
    assert message in line


def test_unreadable_sweep_file_is_named(folder):
    with pytest.raises(sweep_file.SweepError, match="nowhere.yaml: cannot open file"):
        sweep_file.read(str(folder / "nowhere.yaml"))


def test_points_change_keys_together_with_the_grid(folder):
    s = read(folder, "scenario: cell.yaml\nset: {time.end: 2}\nvary: {adhesion.depth: [1, 2]}\npoints:\n"
                     "  - {name: l0.1, adhesion.width: 0.1, adhesion.r_min: 0.3}\n"
                     "  - {name: l0.04, adhesion.r_min: 0.12, adhesion.width: 0.04}\n")
    assert s.varied_keys == ["point", "adhesion.depth"]
    assert [r.name for r in s.runs] == ["l0.1_depth=1", "l0.1_depth=2", "l0.04_depth=1", "l0.04_depth=2"]
    assert s.runs[3].assignments == ["time.end=2", "adhesion.r_min=0.12", "adhesion.width=0.04", "adhesion.depth=2"]
    assert s.runs[2].varied == {"point": "l0.04", "adhesion.depth": "1"}
    alone = read(folder, "scenario: cell.yaml\npoints:\n  - {name: a, x.y: 1}\n  - {name: b, x.y: 2}\n")
    assert [r.name for r in alone.runs] == ["a", "b"] and alone.runs[1].assignments == ["x.y=2"]


@pytest.mark.parametrize("points, message", [
    ("  - {adhesion.width: 0.1}\n", "points[0].name: required value is missing"),
    ("  - {name: a b, x.y: 1}\n", "points[0].name: 'a b' is not usable in a file name"),
    ("  - {name: a}\n", "points[0]: sets no key besides its name"),
    ("  - {name: a, x.y: 1}\n  - {name: b, x.z: 1}\n", "points[1]: must set the same keys as points[0]"),
    ("  - {name: a, x.y: 1}\n  - {name: a, x.y: 2}\n", "points: two points have the same name"),
    ("  - {name: a, adhesion.depth: 1}\n", "points[0].adhesion.depth: is in vary: too"),
    ("  - {name: a, x.y: 1, x.y: 2}\n", "points[0].x.y: given twice"),
])
def test_bad_points(folder, points, message):
    with pytest.raises(sweep_file.SweepError, match=message.replace("[", r"\[").replace("]", r"\]")):
        read(folder, "scenario: cell.yaml\nvary: {adhesion.depth: [1]}\npoints:\n" + points)
