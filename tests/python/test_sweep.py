"""polywall.sweep: the engine of `polywall sweep`, the same results.csv bytes."""

import pytest

import polywall
from conftest import SOURCE, run_polywall

TINY_SWEEP = SOURCE / "tests" / "sweep" / "tiny-sweep.json"  # twelve 60-step runs of a small swarm


def test_sweep_gives_the_cli_results_csv(tmp_path, exe):
    code, _, err = run_polywall(exe, "sweep", str(TINY_SWEEP), "--out", str(tmp_path / "cli"), "--jobs", "2",
                           "--quiet")
    assert code == 0, err
    calls = []
    summary = polywall.sweep(str(TINY_SWEEP), out=str(tmp_path / "py"), jobs=1,
                             progress=lambda done, total: calls.append((done, total)))
    assert summary["planned"] == 12 and summary["simulated"] == 12
    assert summary["results_csv"] == str(tmp_path / "py" / "results.csv")
    assert (tmp_path / "py" / "results.csv").read_bytes() == (tmp_path / "cli" / "results.csv").read_bytes()
    assert calls and calls[-1] == (12, 12)
    # Done runs are found again, not simulated again.
    again = polywall.sweep(str(TINY_SWEEP), out=str(tmp_path / "py"))
    assert again["found_done"] == 12 and again["simulated"] == 0


def test_a_bad_sweep_file_is_a_scenario_error(tmp_path):
    bad = tmp_path / "bad-sweep.json"
    bad.write_text(TINY_SWEEP.read_text().replace('"methods.polygon_wall.H"', '"methods.polygon_wall.h"')
                   .replace('"base": "tiny.json"', f'"base": "{TINY_SWEEP.parent / "tiny.json"}"'))
    with pytest.raises(polywall.ScenarioError) as e:
        polywall.sweep(str(bad), out=str(tmp_path / "out"))
    assert "methods.polygon_wall.h" in str(e.value)


def test_an_exception_in_progress_is_raised_after_the_sweep(tmp_path):
    def progress(done, total):
        raise KeyError("stop")

    with pytest.raises(KeyError):
        polywall.sweep(str(TINY_SWEEP), out=str(tmp_path / "out"), jobs=2, progress=progress)
    assert (tmp_path / "out" / "results.csv").exists()  # the engine finished its work regardless
