"""The safety filter through the module: Result.correction is correction.npy's array, and metrics holds the
safety group as metrics.json does; without the filter there is none."""

import json

import numpy as np
import pytest

import polywall
from conftest import SMALL, run_polywall, small_file
from test_simulate import npy_payload

FILTER = {"control.safety": {"filter": "barrier"}}


@pytest.fixture(scope="module")
def filtered_scenario(tmp_path_factory):
    """The small scenario with the barrier filter."""
    return small_file(tmp_path_factory.mktemp("safety"), "small-safety.json", FILTER)


def test_correction_is_correction_npy_and_its_metrics(filtered_scenario, exe, tmp_path):
    out = tmp_path / "run"
    code, _, err = run_polywall(exe, "run", str(filtered_scenario), "--method", "polygon_wall", "--out", str(out),
                                "--quiet")
    assert code == 0, err
    r = polywall.simulate(polywall.load_scenario(str(filtered_scenario)), "polygon_wall")
    C = r.correction
    assert C.shape == (r.steps + 1, 36) and C.dtype == np.float64
    assert not C.flags.writeable and C.flags.c_contiguous
    assert C.tobytes() == npy_payload(out / "polygon_wall" / "correction.npy")
    expected = json.loads((out / "polygon_wall" / "metrics.json").read_text())
    assert r.metrics["safety"] == expected["safety"]
    # Every step is kept (S = 1), and every step but the last state's is taken: the largest correction of
    # the kept frames before the last is the group's largest, and the changed robot-steps are those above 0.
    assert C[:-1].max() == r.metrics["safety"]["correction_max"]
    assert int((C[:-1] > 0).sum()) == r.metrics["safety"]["changed_steps"]


def test_unfiltered_runs_have_no_correction():
    r = polywall.simulate(polywall.load_scenario(str(SMALL)), "polygon_wall", steps=10)
    assert r.correction is None
    assert r.metrics["safety"] is None
