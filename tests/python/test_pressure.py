"""The MPS pressure through the module: Result.pressure is pressure.npy's array, and metrics holds the
pressure group as metrics.json does; with the Gaussian law there is none."""

import json

import numpy as np
import pytest

import polywall
from conftest import SMALL, run_polywall, small_file
from test_simulate import npy_payload

MPS = {"control.collision": {"law": "mps", "solver": "distributed", "rounds": 2}}


@pytest.fixture(scope="module")
def mps_scenario(tmp_path_factory):
    """The small scenario with the distributed MPS pressure."""
    return small_file(tmp_path_factory.mktemp("mps"), "small-mps.json", MPS)


def test_pressure_is_pressure_npy(mps_scenario, exe, tmp_path):
    out = tmp_path / "run"
    code, _, err = run_polywall(exe, "run", str(mps_scenario), "--method", "polygon_wall", "--save-every", "5",
                                "--out", str(out), "--quiet")
    assert code == 0, err
    r = polywall.simulate(polywall.load_scenario(str(mps_scenario)), "polygon_wall", save_every=5)
    P = r.pressure
    assert P.shape == (200 // 5 + 1, 36) and P.dtype == np.float64
    assert not P.flags.writeable and P.flags.c_contiguous
    assert P.tobytes() == npy_payload(out / "polygon_wall" / "pressure.npy")
    assert (P >= 0).all() and P.max() > 0  # clamped (docs/model.md), and the lattice does get squeezed


def test_metrics_hold_the_pressure_group(mps_scenario, exe, tmp_path):
    out = tmp_path / "run"
    code, _, err = run_polywall(exe, "run", str(mps_scenario), "--method", "polygon_wall", "--out", str(out),
                                "--quiet")
    assert code == 0, err
    expected = json.loads((out / "polygon_wall" / "metrics.json").read_text())
    r = polywall.simulate(polywall.load_scenario(str(mps_scenario)), "polygon_wall")
    assert set(r.metrics["pressure"]) == {"residual_mean", "residual_max", "free_surface_mean",
                                          "iterations_mean", "messages_per_robot"}
    assert r.metrics["pressure"] == expected["pressure"]
    assert r.metrics["pressure"]["iterations_mean"] == 2  # two Jacobi rounds a step
    # Every group of metrics.json is there, and nothing else.
    assert list(r.metrics) == list(expected)


def test_gaussian_runs_have_no_pressure():
    r = polywall.simulate(polywall.load_scenario(str(SMALL)), "polygon_wall", steps=10)
    assert r.pressure is None
    assert r.metrics["pressure"] is None
