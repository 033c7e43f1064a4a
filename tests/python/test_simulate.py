"""simulate: the same bits as `polywall run`, progress, a stop from the callback, the GIL released."""

import json
import pathlib
import threading
import time

import numpy as np
import pytest

import polywall
from conftest import SMALL, cli_message, run_polywall


@pytest.fixture(scope="module")
def cli_run(tmp_path_factory, exe):
    """`polywall run` of the small scenario, every 5th step kept: its output folder."""
    out = tmp_path_factory.mktemp("cli") / "small"
    code, _, err = run_polywall(exe, "run", str(SMALL), "--save-every", "5", "--out", str(out), "--quiet")
    assert code == 0, err
    return out


@pytest.fixture(scope="module")
def runs():
    return polywall.simulate(polywall.load_scenario(str(SMALL)), save_every=5, threads=2)


def npy_payload(path):
    """The array bytes of a .npy 1.0 file: after its magic, version, header length and header."""
    data = pathlib.Path(path).read_bytes()
    assert data[:8] == b"\x93NUMPY\x01\x00"
    header_len = int.from_bytes(data[8:10], "little")
    return data[10 + header_len:]


@pytest.mark.parametrize("method", ["potential", "polygon_wall"])
def test_trajectory_bytes_equal_the_cli(runs, cli_run, method):
    r = runs[method]
    assert r.method == method and r.steps == 200 and r.save_every == 5
    assert r.trajectory.shape == (200 // 5 + 1, 36, 2) and r.trajectory.dtype == np.float64
    assert r.trajectory.flags.c_contiguous
    assert r.trajectory.tobytes() == npy_payload(cli_run / method / "trajectory.npy")


def test_trajectory_is_a_view_not_a_copy(runs):
    r = runs["polygon_wall"]
    a, b = r.trajectory, r.trajectory
    assert not a.flags.owndata and np.shares_memory(a, b)
    assert not a.flags.writeable  # shared, so not to be written through
    del r  # the array keeps the run alive
    assert np.isfinite(a).all()


@pytest.mark.parametrize("method", ["potential", "polygon_wall"])
def test_metrics_are_metrics_json(runs, cli_run, method):
    expected = json.loads((cli_run / method / "metrics.json").read_text())
    got = dict(runs[method].metrics)
    assert list(got) == list(expected)
    assert got.pop("seconds") > 0 and expected.pop("seconds") > 0  # wall times, of two different runs
    assert got == expected


def test_tracked_and_series_are_the_cli_columns(runs, cli_run):
    r = runs["polygon_wall"]
    table = np.genfromtxt(cli_run / "polygon_wall" / "tracked.csv", delimiter=",", names=True)
    # Robot 8 is row 2, column 2 of the 6 x 6 grid: neighbours 2, 7, 9 and 14 (id = (col-1)*rows + row).
    assert sorted(k for k in r.tracked[8] if k != "wall") == [2, 7, 9, 14]
    for key, column in r.tracked[8].items():
        assert column.shape == (201,)
        np.testing.assert_array_equal(column, table[f"d8_{key}"])
    assert set(r.series) == {"min_pair_distance", "min_wall_distance", "formation_rms"}
    # The closest pair over the run is the metric's, at the metric's step.
    m = r.metrics["robot_robot"]
    assert r.series["min_pair_distance"].min() == m["min_distance"]
    assert r.series["min_pair_distance"][m["min_step"]] == m["min_distance"]


def test_one_method_gives_one_result_and_threads_do_not_change_bits(runs):
    sc = polywall.load_scenario(str(SMALL))
    one = polywall.simulate(sc, "potential", save_every=5, threads=1)
    assert isinstance(one, polywall.Result)
    assert one.trajectory.tobytes() == runs["potential"].trajectory.tobytes()


def test_bad_arguments_raise_scenario_errors():
    sc = polywall.load_scenario(str(SMALL))
    with pytest.raises(polywall.ScenarioError, match="did you mean 'polygon_wall'"):
        polywall.simulate(sc, "polygon-wall")
    with pytest.raises(polywall.ScenarioError, match="save_every=0"):
        polywall.simulate(sc, "potential", save_every=0)
    doc = json.loads(SMALL.read_text())
    del doc["methods"]["potential"]
    only_wall = polywall.parse_scenario(json.dumps(doc), source="wall-only.json")
    with pytest.raises(polywall.ScenarioError, match=r"wall-only.json defines no methods.potential"):
        polywall.simulate(only_wall, "potential")


def test_divergence_raises_the_cli_message(tmp_path, exe):
    doc = json.loads(SMALL.read_text())
    doc["control"]["k_g"] = 1e12  # a goal gain far too strong for a stable step
    path = tmp_path / "unstable.json"
    path.write_text(json.dumps(doc))
    with pytest.raises(polywall.SimulationError) as e:
        polywall.simulate(polywall.load_scenario(str(path)), "polygon_wall", steps=50)
    assert isinstance(e.value, RuntimeError)
    code, _, err = run_polywall(exe, "run", str(path), "--method", "polygon_wall", "--steps", "50", "--quiet",
                           "--out", str(tmp_path / "out"))
    assert code == 1
    assert cli_message(err, "run") == "failed: " + str(e.value)


def test_progress_is_called_up_to_the_total():
    calls = []
    sc = polywall.load_scenario(str(SMALL))
    polywall.simulate(sc, progress=lambda d, t: calls.append((d, t)), threads=1)
    assert calls, "progress was never called"
    assert all(t == 400 for _, t in calls)  # both methods' 200 steps
    done = [d for d, _ in calls]
    assert done == sorted(done) and done[-1] == 400


class Stop(Exception):
    pass


@pytest.mark.parametrize("threads", [1, 2])
def test_an_exception_in_progress_stops_the_run(threads):
    sc = polywall.load_scenario(str(SMALL))
    calls = []

    def progress(done, total):
        calls.append(done)
        raise Stop("enough")

    with pytest.raises(Stop, match="enough"):
        polywall.simulate(sc, steps=100_000, progress=progress, threads=threads)
    assert len(calls) == 1  # nothing more was heard from either method once it raised
    # The module is fine afterwards.
    assert polywall.simulate(sc, "potential", steps=10).steps == 10


def test_the_gil_is_released_while_simulating():
    # A 20 x 20 swarm for long enough (a fraction of a second) that a thread scheduled at all runs during it.
    doc = json.loads(SMALL.read_text())
    doc["swarm"].update(rows=20, cols=20)
    doc["tracked"] = []
    sc = polywall.parse_scenario(json.dumps(doc), source="big.json")
    stamps, stop = [], threading.Event()

    def other_thread():
        while not stop.is_set():
            stamps.append(time.monotonic())
            for _ in range(1000):  # pure Python: runs only while this thread holds the GIL
                pass

    t = threading.Thread(target=other_thread)
    t.start()
    t0 = time.monotonic()
    polywall.simulate(sc, "polygon_wall", steps=3000)
    t1 = time.monotonic()
    stop.set()
    t.join()
    # Holding the GIL through the run would leave no stamp inside it at all; released, the other thread
    # keeps stamping throughout. The middle half of the run is checked, away from its start and end.
    lo, hi = t0 + (t1 - t0) / 4, t1 - (t1 - t0) / 4
    inside = [s for s in stamps if lo < s < hi]
    assert len(inside) >= 3, f"{len(inside)} stamps of another thread in the middle of a {t1 - t0:.2f} s run"
