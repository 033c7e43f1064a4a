"""A trajectory from anywhere (MATLAB's writematrix, another simulator, this script's numpy.savetxt) as a
contender (docs/scenarios.md, "Your own method"): columns step,id,x,y with the paper's 1-based ids, every
robot at every step, in any order. polywall checks it against the scenario and measures it exactly as
its own runs; `polywall report OUT/diamond-csv.json` shows it beside polygon_wall.

    PYTHONPATH=build/python python3 examples/import_csv.py [OUT [STEPS]]   (OUT: out/csv)
"""

import json
import pathlib
import sys

import numpy as np

import polywall


def main(out="out/csv", steps=400):
    here = pathlib.Path(__file__).resolve().parent
    base = json.loads((here.parent / "scenarios" / "paper-diamond.json").read_text())
    base.update(name="diamond-csv", steps=int(steps),
                description="The paper's diamond: polygon_wall beside a trajectory written by "
                            "numpy.savetxt (examples/import_csv.py).")
    base["snapshots"] = [s for s in base["snapshots"] if s <= int(steps)]
    sc = polywall.parse_scenario(json.dumps(base), "diamond-csv.json")
    start = polywall.simulate(sc, "polygon_wall", steps=0).trajectory[0]  # (N, 2): the scenario's start

    # "Your method": every robot glides right at 0.03 a step and sidesteps the diamond's centre.
    k = np.arange(sc.steps + 1)[:, None, None]
    p = start[None] + k * np.array([0.03, 0.0])
    dy = p[..., 1] - 170.0
    p[..., 1] += np.sign(dy + 1e-9) * 4.0 * np.exp(-((p[..., 0] - 59.5) / 6.0) ** 2) * (k[..., 0] > 0)

    n = sc.robots
    rows = np.column_stack([np.repeat(k.ravel(), n), np.tile(np.arange(1, n + 1), sc.steps + 1),
                            p.reshape(-1, 2)])
    folder = pathlib.Path(out)
    folder.mkdir(parents=True, exist_ok=True)
    np.savetxt(folder / "mine.csv", rows, fmt=["%d", "%d", "%.17g", "%.17g"], delimiter=",",
               header="step,id,x,y", comments="")
    base["contenders"] = [{"name": "polygon_wall"}, {"name": "mine", "trajectory": "mine.csv"}]
    (folder / "diamond-csv.json").write_text(json.dumps(base, indent=2))
    print(f"polywall report {folder / 'diamond-csv.json'} --out {folder}/report")


if __name__ == "__main__":
    main(*sys.argv[1:])
