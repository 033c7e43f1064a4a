"""simulate(controller=...): the state is what docs/python.md says (polygon_wall's law rebuilt from it
gives polygon_wall's run), the filter applies after it, and bad returns stop the run naming the step."""

import json

import numpy as np
import pytest

import polywall
from conftest import SMALL, SOURCE

DIAMOND = SOURCE / "scenarios" / "paper-diamond.json"
# Within 500 steps of the diamond only the order of the repulsion's sum differs from polywall's: a few
# ulps a step, which the stable formation keeps from growing.
REPRODUCED = 1e-9


def polygon_wall_law(sc):
    """polygon_wall's nominal input (eq. 24, section 3.2, section 4.2 and eq. 26) from the state alone."""
    text = json.loads(sc.text)
    c, wall = text["control"], text["methods"]["polygon_wall"]
    gain = c["alpha"] * 2 * c["k_c"] / c["sigma_c"] ** 2

    def law(state):
        p = state.positions
        start, index = state.neighbour_start, state.neighbour_index
        i = np.repeat(np.arange(state.robots), np.diff(start))
        d = p[i] - p[index]
        rep = np.zeros_like(p)
        np.add.at(rep, i, gain * d * np.exp(-(d * d).sum(axis=1) / c["sigma_c"] ** 2)[:, None])
        s = state.wall_distance[:, None]
        push = np.where(s < wall["H"], wall["k_w"] * (wall["H"] - np.minimum(s, wall["H"])), 0.0)
        return state.formation + state.goal + rep + push * state.wall_normal

    return law


def test_polygon_wall_rebuilt_from_the_state_follows_polygon_wall():
    sc = polywall.load_scenario(str(DIAMOND))
    mine = polywall.simulate(sc, controller=polygon_wall_law(sc), name="mine", steps=500, save_every=10)
    theirs = polywall.simulate(sc, "polygon_wall", steps=500, save_every=10)
    assert np.abs(mine.trajectory - theirs.trajectory).max() <= REPRODUCED


def test_state_is_read_only_and_shaped():
    sc = polywall.load_scenario(str(SMALL))
    seen = {}

    def f(state):
        if state.step == 1:
            seen["shapes"] = (state.positions.shape, state.last_input.shape, state.formation.shape,
                              state.goal.shape, state.wall_distance.shape, state.wall_normal.shape,
                              state.neighbour_start.shape)
            seen["last"] = state.last_input.copy()
            with pytest.raises(ValueError):
                state.positions[0, 0] = 1.0
            seen["p0"] = state.positions.copy()
        return np.full((state.robots, 2), 0.01)

    r = polywall.simulate(sc, controller=f, name="drift", steps=3)
    n = sc.robots
    assert seen["shapes"] == ((n, 2), (n, 2), (n, 2), (n, 2), (n,), (n, 2), (n + 1,))
    assert np.all(seen["last"] == 0.01)  # the input of step 0, applied
    assert np.array_equal(r.trajectory[1], seen["p0"])
    assert r.name == "drift"


def test_helpers_are_measured_when_read_and_only_during_the_call():
    """A helper read twice in a step is the same view; each step's is that step's; asked for after the
    call, it is an error rather than a stale step (docs/python.md, "Your own controller")."""
    sc = polywall.load_scenario(str(SMALL))
    seen = {}

    def f(state):
        if state.step in (1, 2):
            assert state.goal is state.goal and state.neighbour_index is state.neighbour_index
            seen[state.step] = state.goal.copy()
            seen["state"] = state
        return np.full((state.robots, 2), 0.01)

    polywall.simulate(sc, controller=f, name="drift", steps=3)
    assert not np.array_equal(seen[1], seen[2])  # the swarm moved: each step measured its own
    with pytest.raises(RuntimeError, match="during the controller's call only"):
        seen["state"].goal
    assert seen["state"].positions.shape == (sc.robots, 2)  # the bound views stay readable


def test_the_filter_applies_after_the_controller():
    sc = polywall.load_scenario(str(SMALL)).with_values({"control.safety": {"filter": "barrier"}})
    r = polywall.simulate(sc, controller=lambda s: np.zeros((s.robots, 2)) + [0.2, 0.0], name="rush", steps=60)
    assert r.correction is not None and r.metrics["safety"] is not None


@pytest.mark.parametrize("ret, expected", [
    (lambda s: np.zeros((s.robots, 3)), "step 4: the controller returned an array of shape"),
    (lambda s: np.full((s.robots, 2), np.nan), "step 4: the controller returned nan for robot 1 (row 0)"),
    (lambda s: None, "step 4: the controller returned NoneType"),
])
def test_a_bad_return_names_the_step(ret, expected):
    sc = polywall.load_scenario(str(SMALL))
    f = lambda s: ret(s) if s.step == 4 else np.zeros((s.robots, 2))  # noqa: E731
    with pytest.raises(polywall.SimulationError, match="^bad: " + expected.replace("(", r"\(").replace(")", r"\)")):
        polywall.simulate(sc, controller=f, name="bad", steps=10)


def test_an_exception_names_the_step_and_is_the_cause():
    def f(state):
        if state.step == 7:
            raise KeyError("boom")
        return np.zeros((state.robots, 2))

    with pytest.raises(polywall.SimulationError, match="^bad: step 7: the controller raised KeyError") as e:
        polywall.simulate(polywall.load_scenario(str(SMALL)), controller=f, name="bad", steps=10)
    assert isinstance(e.value.__cause__, KeyError)


def test_save_run_writes_a_run_folder(tmp_path):
    sc = polywall.load_scenario(str(SMALL))
    r = polywall.simulate(sc, controller=lambda s: s.formation + s.goal, name="mine", steps=20)
    folder = polywall.save_run(r, str(tmp_path))
    assert folder.endswith("/mine")
    saved = np.load(folder + "/trajectory.npy")
    assert np.array_equal(saved, r.trajectory)
    assert json.loads((tmp_path / "mine" / "metrics.json").read_text())["contender"] == "mine"


def test_save_run_into_a_folder_keeps_the_runs_already_there(tmp_path):
    """Two controllers saved into one folder: summary.json lists both, each as its own metrics.json says;
    saving a run of another scenario there is refused, leaving the summary as it was."""
    sc = polywall.load_scenario(str(SMALL))
    first = polywall.simulate(sc, controller=lambda s: s.formation + s.goal, name="first", steps=20)
    second = polywall.simulate(sc, controller=lambda s: 0.5 * s.goal, name="second", steps=20)
    polywall.save_run(first, str(tmp_path))
    polywall.save_run(second, str(tmp_path))
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert sorted(summary["methods"]) == ["first", "second"]
    for name in ("first", "second"):
        assert summary["methods"][name] == json.loads((tmp_path / name / "metrics.json").read_text())
    polywall.save_run(first, str(tmp_path))  # again: its entry replaced, the other kept
    assert sorted(json.loads((tmp_path / "summary.json").read_text())["methods"]) == ["first", "second"]

    other = json.loads(sc.text)
    other["name"] = "another"
    (tmp_path / "other.json").write_text(json.dumps(other))
    elsewhere = polywall.simulate(polywall.load_scenario(str(tmp_path / "other.json")), "polygon_wall",
                                  steps=20)
    before = (tmp_path / "summary.json").read_text()
    with pytest.raises(polywall.ScenarioError, match="summary.json: the summary of another scenario's runs"):
        polywall.save_run(elsewhere, str(tmp_path))
    assert (tmp_path / "summary.json").read_text() == before
