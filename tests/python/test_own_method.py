"""Your own method beside polywall's, through the command line: examples/social_force.py's runs and
examples/import_csv.py's trajectory as contenders of `polywall report`; a bad import is exit 2 naming
the file."""

import importlib.util
import json

import numpy as np
import pytest

from conftest import SOURCE, cli_message, run_polywall

STEPS = 120  # enough for the swarm to move; the examples' own default is the whole scenario


def example(name):
    spec = importlib.util.spec_from_file_location(name, SOURCE / "examples" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_social_force_runs_are_contenders_of_the_report(tmp_path, exe):
    example("social_force").main(str(tmp_path), STEPS)
    code, _, err = run_polywall(exe, "report", str(tmp_path / "u-trap-mine.json"), "--out",
                                str(tmp_path / "report"), "--runs", str(tmp_path / "runs"))
    assert code == 0, err
    report = json.loads((tmp_path / "report" / "report.json").read_text())
    text = json.dumps(report)
    for name in ("polygon_wall", "potential", "social-force", "social-force-safe"):
        assert f'"{name}"' in text, name
    page = (tmp_path / "report" / "index.html").read_text()
    assert "Methods of your own" in page and "run folder" in page


def test_a_csv_trajectory_is_a_contender_of_the_report(tmp_path, exe):
    example("import_csv").main(str(tmp_path), 60)
    code, _, err = run_polywall(exe, "report", str(tmp_path / "diamond-csv.json"), "--out",
                                str(tmp_path / "report"), "--runs", str(tmp_path / "runs"))
    assert code == 0, err
    page = (tmp_path / "report" / "index.html").read_text()
    assert "mine (your own)" in page and "A trajectory holds positions only" in page


@pytest.mark.parametrize("damage, expected", [
    (lambda rows: rows[rows[:, 1] != 7], "mine.csv: no row for robot 7 at step 0"),
    (lambda rows: np.where((np.arange(len(rows)) == 40)[:, None] & (np.arange(4) == 2), np.nan, rows),
     "mine.csv: row 42: robot 41 at step 0 is at (nan, "),
    (lambda rows: rows + [0, 0, 1e-3, 0], "mine.csv: robot 1 starts at"),
    (lambda rows: np.where((np.arange(len(rows)) == 40)[:, None] & (np.arange(4) == 1), 1601, rows),
     "mine.csv: row 42: id 1601: expected 1 to N = 1600"),
])
def test_a_bad_csv_is_exit_2_naming_it(tmp_path, exe, damage, expected):
    example("import_csv").main(str(tmp_path), 10)
    rows = np.loadtxt(tmp_path / "mine.csv", delimiter=",", skiprows=1)
    rows = damage(rows)
    np.savetxt(tmp_path / "mine.csv", rows, fmt=["%d", "%d", "%.17g", "%.17g"], delimiter=",",
               header="step,id,x,y", comments="")
    code, _, err = run_polywall(exe, "report", str(tmp_path / "diamond-csv.json"), "--out",
                                str(tmp_path / "report"), "--runs", str(tmp_path / "runs"))
    assert code == 2, err
    assert expected in cli_message(err, "report"), err


def test_a_truncated_npy_is_exit_2_naming_it(tmp_path, exe):
    example("import_csv").main(str(tmp_path), 10)
    rows = np.loadtxt(tmp_path / "mine.csv", delimiter=",", skiprows=1)
    frames = np.zeros((11, 1600, 2))
    frames[rows[:, 0].astype(int), rows[:, 1].astype(int) - 1] = rows[:, 2:]
    np.save(tmp_path / "mine.npy", frames)
    sc = json.loads((tmp_path / "diamond-csv.json").read_text())
    sc["contenders"][1] = {"name": "mine", "trajectory": "mine.npy"}
    (tmp_path / "npy.json").write_text(json.dumps(sc))
    data = (tmp_path / "mine.npy").read_bytes()
    (tmp_path / "mine.npy").write_bytes(data[:-100])
    code, _, err = run_polywall(exe, "report", str(tmp_path / "npy.json"), "--out", str(tmp_path / "report"),
                                "--runs", str(tmp_path / "runs"))
    assert code == 2, err
    assert "mine.npy: holds" in err and "truncated or damaged" in err, err
    (tmp_path / "mine.npy").write_bytes(data)
    np.save(tmp_path / "mine.npy", frames[:, :1599])
    code, _, err = run_polywall(exe, "report", str(tmp_path / "npy.json"), "--out", str(tmp_path / "report"),
                                "--runs", str(tmp_path / "runs"))
    assert code == 2 and "1599 robots, the scenario has N = 1600" in err, err


def npy_scenario(tmp_path, frames, save_every=1):
    """examples/import_csv.py's scenario (10 steps) with its trajectory as mine.npy (frames kept every
    save_every steps), as `polywall report` and `validate` take it."""
    example("import_csv").main(str(tmp_path), 10)
    sc = json.loads((tmp_path / "diamond-csv.json").read_text())
    sc["contenders"][1] = {"name": "mine", "trajectory": "mine.npy"}
    if save_every != 1:
        sc["contenders"][1]["save_every"] = save_every
    (tmp_path / "npy.json").write_text(json.dumps(sc))
    np.save(tmp_path / "mine.npy", frames)
    return tmp_path / "npy.json"


def example_frames(tmp_path):
    example("import_csv").main(str(tmp_path), 10)
    rows = np.loadtxt(tmp_path / "mine.csv", delimiter=",", skiprows=1)
    frames = np.zeros((11, 1600, 2))
    frames[rows[:, 0].astype(int), rows[:, 1].astype(int) - 1] = rows[:, 2:]
    return frames


def nan_at(frames, f, i):
    frames = frames.copy()
    frames[f, i, 1] = np.nan
    return frames


def moved(frames):
    frames = frames.copy()
    frames[0, 4] += [0.0, 1e-3]
    return frames


# Each bad import the issue names, through both commands: exit 2, the file and what is wrong named.
@pytest.mark.parametrize("command", ["report", "validate"])
@pytest.mark.parametrize("damage, expected", [
    (lambda f: f[:, :1599], "mine.npy: shape (11, 1599, 2): 1599 robots, the scenario has N = 1600"),
    (lambda f: f[:10], "mine.npy: 10 frames (steps 0 to 9, save_every 1): the scenario's 10 steps need 11"),
    (lambda f: nan_at(f, 6, 40), "mine.npy: index [6, 40, 1] (step 6, robot 41) is nan"),
    (moved, "mine.npy: robot 5 starts at"),
])
def test_a_bad_npy_is_exit_2_naming_it(tmp_path, exe, command, damage, expected):
    path = npy_scenario(tmp_path, damage(example_frames(tmp_path)))
    args = [command, str(path)] + (["--out", str(tmp_path / "report"), "--runs", str(tmp_path / "runs")]
                                   if command == "report" else [])
    code, out, err = run_polywall(exe, *args)
    assert code == 2, (out, err)
    assert expected in err, err


@pytest.mark.parametrize("command", ["report", "validate"])
def test_a_truncated_npy_is_exit_2_through_both_commands(tmp_path, exe, command):
    path = npy_scenario(tmp_path, example_frames(tmp_path))
    data = (tmp_path / "mine.npy").read_bytes()
    (tmp_path / "mine.npy").write_bytes(data[:-100])
    args = [command, str(path)] + (["--out", str(tmp_path / "report"), "--runs", str(tmp_path / "runs")]
                                   if command == "report" else [])
    code, _, err = run_polywall(exe, *args)
    assert code == 2 and "mine.npy: holds" in err and "truncated or damaged" in err, err


def test_frames_every_5_steps_are_a_contender_and_say_so(tmp_path, exe):
    """The report draws this scenario every 5 steps: frames kept every 5 steps serve it (every 2 would
    not, and the message says what would)."""
    frames = example_frames(tmp_path)
    path = npy_scenario(tmp_path, frames[::2], save_every=2)
    code, _, err = run_polywall(exe, "report", str(path), "--out", str(tmp_path / "report"), "--runs",
                                str(tmp_path / "runs"))
    assert code == 2 and "mine.npy: kept every 2 steps, the report draws every 5" in err, err
    path = npy_scenario(tmp_path, frames[::5], save_every=5)
    code, out, err = run_polywall(exe, "validate", str(path))
    assert code == 0, err
    code, _, err = run_polywall(exe, "report", str(path), "--out", str(tmp_path / "report"), "--runs",
                                str(tmp_path / "runs"))
    assert code == 0, err
    assert "mine's frames are 5 steps apart" in (tmp_path / "report" / "index.html").read_text()
    sc = json.loads(path.read_text())
    sc["contenders"][1]["save_every"] = 3
    path.write_text(json.dumps(sc))
    code, _, err = run_polywall(exe, "validate", str(path))
    assert code == 2 and "mine.npy: save_every = 3 does not divide the scenario's 10 steps" in err, err
