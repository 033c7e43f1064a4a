"""The paper's diamond from Python, as a notebook would do it: both methods, robot 59's wall distance.

Run it as a plain script (/usr/bin/python3 examples/notebook.py) or paste it into Jupyter. With
matplotlib installed it also draws the distance plot into robot59_wall.png (or inline in a notebook).
"""

import pathlib

import polywall

here = pathlib.Path(__file__).resolve().parent
sc = polywall.load_scenario(str(here.parent / "scenarios" / "paper-diamond.json"))
runs = polywall.simulate(sc, save_every=10)  # both methods, side by side, the GIL released

for method, r in runs.items():
    m = r.metrics["robot_obstacle"]
    wall = r.tracked[59]["wall"]
    print(f"{method:>13}: closest wall approach {m['min_distance']:.3f} (step {m['min_step']}, "
          f"robot {m['min_robot']}); robot 59 at least {wall.min():.3f} from the wall; "
          f"trajectory {r.trajectory.shape}")

try:
    import matplotlib
except ImportError:
    print("matplotlib is not installed: no plot")
else:
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 3.5))
    for method, r in runs.items():
        ax.plot(r.tracked[59]["wall"], label=method)
    ax.set_xlabel("step")
    ax.set_ylabel("robot 59's signed distance to the wall")
    ax.legend()
    fig.tight_layout()
    fig.savefig("robot59_wall.png", dpi=150)
    print("wrote robot59_wall.png")
