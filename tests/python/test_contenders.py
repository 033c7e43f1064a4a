"""simulate by contender: a scenario's `contenders` by name, each the same trajectory bytes as
`polywall run` writes in its folder; a scenario without them by its methods' names, as before."""

import numpy as np
import pytest

import polywall
from conftest import SOURCE, run_polywall

CONTENDERS = SOURCE / "tests" / "app" / "contenders.json"  # small.json's swarm, four contenders


def test_a_scenario_names_its_contenders(small_path):
    assert polywall.load_scenario(str(CONTENDERS)).contenders == [
        "polygon_wall", "pw-safe", "pw-guided", "potential-mps"]
    assert polywall.load_scenario(small_path).contenders == ["potential", "polygon_wall"]


def test_each_contender_is_the_cli_run(tmp_path, exe):
    out = tmp_path / "cli"
    code, _, err = run_polywall(exe, "run", str(CONTENDERS), "--out", str(out), "--quiet", "--steps", "40")
    assert code == 0, err
    sc = polywall.load_scenario(str(CONTENDERS))
    runs = polywall.simulate(sc, ["pw-guided", "potential-mps"], steps=40, threads=2)
    assert list(runs) == ["pw-guided", "potential-mps"]
    assert runs["potential-mps"].method == "potential"
    for name, r in runs.items():
        np.testing.assert_array_equal(r.trajectory, np.load(out / name / "trajectory.npy"))
    one = polywall.simulate(sc, "pw-safe", steps=40)
    np.testing.assert_array_equal(one.trajectory, np.load(out / "pw-safe" / "trajectory.npy"))


def test_an_unknown_contender_is_named():
    sc = polywall.load_scenario(str(CONTENDERS))
    with pytest.raises(polywall.ScenarioError, match="pw-saf.*did you mean 'pw-safe'"):
        polywall.simulate(sc, "pw-saf", steps=1)
