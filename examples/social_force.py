"""A method of your own beside polywall's: the social-force model (Helbing & Molnar 1995) as a Python
controller, on the u-trap, bare and under polywall's safety filter (docs/python.md, "Your own
controller"). Each run is saved as a run folder that a scenario's contenders name as {"run": ...}, so
`polywall report OUT/u-trap-mine.json` shows it beside polygon_wall and the potential method.

    PYTHONPATH=build/python python3 examples/social_force.py [OUT [STEPS]]   (OUT: out/mine)
"""

import json
import pathlib
import sys

import numpy as np

import polywall

V0, TAU = 0.025, 10.0  # desired speed (units a step) and relaxation time (steps)
A_R, B_R = 0.1, 0.2  # robot repulsion: strength and range
A_W, B_W = 0.05, 0.2  # wall repulsion: strength and range


def social_force(state):
    """u_i = (v0 e_i - u_i) / tau + sum_j A_r exp(-d_ij / B_r) n_ij + A_w exp(-s_i / B_w) n_i."""
    p, last = state.positions, state.last_input
    goal = state.goal  # towards the goal, or along the field when control.guidance says so
    speed = np.linalg.norm(goal, axis=1, keepdims=True)
    e = np.divide(goal, speed, out=np.zeros_like(goal), where=speed > 0)
    u = last + (V0 * e - last) / TAU  # the driving term relaxes the velocity towards v0 e
    start, index = state.neighbour_start, state.neighbour_index
    i = np.repeat(np.arange(state.robots), np.diff(start))  # each listed pair (i, index)
    d = p[i] - p[index]
    dist = np.linalg.norm(d, axis=1, keepdims=True)
    push = A_R * np.exp(-dist / B_R) * d / np.maximum(dist, 1e-12)
    np.add.at(u, i, push)
    s = state.wall_distance[:, None]
    near = np.isfinite(s)  # +inf without obstacles
    u += np.where(near, A_W * np.exp(-np.where(near, s, 0) / B_W), 0) * state.wall_normal
    return u + state.formation  # keep the lattice as polywall's methods do


def main(out="out/mine", steps=None):
    """Runs the controller bare and filtered, saves both runs under OUT and writes OUT/u-trap-mine.json:
    the u-trap with polygon_wall, the potential method and the two runs as its contenders."""
    here = pathlib.Path(__file__).resolve().parent
    base = json.loads((here.parent / "scenarios" / "compare" / "u-trap.json").read_text())
    base["name"] = "u-trap-mine"
    base["description"] = ("The suite's U-shaped trap: polygon_wall and the potential method beside the "
                           "social-force model (Helbing & Molnar 1995) as a Python controller, bare and "
                           "under the safety filter (examples/social_force.py).")
    if steps is not None:
        base["steps"] = int(steps)
        base["snapshots"] = [s for s in base["snapshots"] if s <= int(steps)]
    base["contenders"] = [{"name": "polygon_wall"}, {"name": "potential"}]
    sc = polywall.parse_scenario(json.dumps(base), "u-trap-mine.json")
    filtered = sc.with_values({"control.safety": {"filter": "barrier"}})
    for name, scenario in (("social-force", sc), ("social-force-safe", filtered)):
        r = polywall.simulate(scenario, controller=social_force, name=name, neighbour_range=1.5)
        print(polywall.save_run(r, out), json.dumps(r.metrics["robot_robot"]))
        base["contenders"].append({"name": name, "run": name})  # relative to the scenario file
    path = pathlib.Path(out) / "u-trap-mine.json"
    path.write_text(json.dumps(base, indent=2))
    print(f"polywall report {path} --out {out}/report")


if __name__ == "__main__":
    main(*sys.argv[1:])
