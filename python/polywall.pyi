"""polywall: the potential and polygon_wall obstacle-avoidance methods of Shibahara & Sawada, from Python.

Type stub of the compiled module; the docstrings there (help(polywall.simulate)) say the same at length.
"""

from typing import Callable, Literal, Mapping, Optional, Sequence, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str

MethodName = Literal["potential", "polygon_wall"]

class ScenarioError(ValueError):
    """Bad input; the message is the command line's: 'FILE: JSON.PATH: what was expected'."""

class SimulationError(RuntimeError):
    """A run that cannot go on, e.g. one whose inputs ran away."""

class Scenario:
    """A validated scenario. Made by load_scenario or parse_scenario; immutable."""

    @property
    def name(self) -> str: ...
    @property
    def description(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def steps(self) -> int: ...
    @property
    def robots(self) -> int: ...
    @property
    def methods(self) -> list[str]: ...
    @property
    def contenders(self) -> list[str]:
        """What simulate compares, in order: the names of its `contenders`, or else its methods'."""
    @property
    def tracked(self) -> list[int]: ...
    @property
    def hash(self) -> str: ...
    @property
    def text(self) -> str: ...
    def with_values(self, values: Mapping[str, object]) -> Scenario:
        """A new scenario with values set at sweep-style paths ('methods.polygon_wall.k_w',
        'obstacles[0].vertices[1][0]'), validated again. Raises ScenarioError naming the path."""

class Result:
    """One method's run. Its arrays are read-only views of the run's memory."""

    @property
    def method(self) -> str: ...
    @property
    def name(self) -> str:
        """The contender's name: the method's for a built-in run, simulate(name=...) for a controller's."""
    @property
    def steps(self) -> int: ...
    @property
    def save_every(self) -> int: ...
    @property
    def seconds(self) -> float: ...
    @property
    def trajectory(self) -> npt.NDArray[np.float64]:
        """(floor(K/S)+1, N, 2): positions after 0, S, 2S, ... steps; robot id i at index i-1."""
    @property
    def pressure(self) -> Optional[npt.NDArray[np.float64]]:
        """(floor(K/S)+1, N): the MPS pressure of the step from each frame (pressure.npy); None with the Gaussian."""
    @property
    def correction(self) -> Optional[npt.NDArray[np.float64]]:
        """(floor(K/S)+1, N): the safety filter's |u - u_nom| of the step from each frame (correction.npy); None without it."""
    @property
    def tracked(self) -> dict[int, dict[Union[int, str], npt.NDArray[np.float64]]]:
        """{robot id: {neighbour id: distance, 'wall': signed wall distance}}, each of K+1 steps."""
    @property
    def series(self) -> dict[str, npt.NDArray[np.float64]]:
        """'min_pair_distance', 'min_wall_distance', 'formation_rms', each of K+1 steps."""
    @property
    def metrics(self) -> dict[str, object]:
        """The keys and values of metrics.json: every group, 'pressure' and 'safety' included (None where off)."""

def load_scenario(path: str) -> Scenario:
    """Reads, parses and validates a scenario file as the polywall command does. Raises ScenarioError."""

def parse_scenario(text: str, source: str = "<string>") -> Scenario:
    """Parses and validates JSON text; `source` names it in messages. Raises ScenarioError."""

Progress = Callable[[int, int], object]

class ControllerState:
    """What a controller sees of one step (docs/python.md, "Your own controller"). Every array is a
    read-only view of polywall's memory for this step (no copy), valid until the call returns: copy one to
    keep it. formation, goal, wall_distance, wall_normal and the neighbours are measured on first access
    within the call; asked for after it, they raise RuntimeError."""

    step: int
    """k: the positions are those after k steps."""
    robots: int
    """N."""
    neighbour_range: float
    """The range of neighbour_index, as simulate(neighbour_range=...) set it."""
    positions: npt.NDArray[np.float64]
    """(N, 2): p_i at step k; robot id i at index i-1."""
    last_input: npt.NDArray[np.float64]
    """(N, 2): the input applied at step k-1 (after the filter); zeros at step 0."""
    formation: npt.NDArray[np.float64]
    """(N, 2): u_f, eq. 24."""
    goal: npt.NDArray[np.float64]
    """(N, 2): u_g, section 3.2, or along the navigation field when control.guidance says so."""
    wall_distance: npt.NDArray[np.float64]
    """(N,): signed distance to the nearest obstacle; +inf without obstacles. Exact below
    max(r, H, safety.wall_range), a lower bound beyond."""
    wall_normal: npt.NDArray[np.float64]
    """(N, 2): the outward unit normal at the nearest obstacle; zero where wall_distance is a bound."""
    obstacle_distance: npt.NDArray[np.float64]
    """(N, M): the signed distance to each obstacle, as wall_distance."""
    neighbour_start: npt.NDArray[np.int32]
    """(N+1,): robot i's neighbours are neighbour_index[start[i]:start[i+1]]."""
    neighbour_index: npt.NDArray[np.int32]
    """Indices (id - 1) of the robots within neighbour_range, ascending per robot, each pair under both."""

Controller = Callable[[ControllerState], npt.ArrayLike]

@overload
def simulate(scenario: Scenario, method: str, *, steps: Optional[int] = None, save_every: int = 1,
             threads: int = 0, progress: Optional[Progress] = None) -> Result: ...
@overload
def simulate(scenario: Scenario, method: Optional[Sequence[str]] = None, *,
             steps: Optional[int] = None, save_every: int = 1, threads: int = 0, progress: Optional[Progress] = None) -> dict[str, Result]:
    """Simulates one contender (-> Result) or several side by side (-> {name: Result}), the GIL released.
    A name is a contender's (Scenario.contenders: a scenario without `contenders` names them after its
    methods); None is every contender, in the scenario's order.

    progress receives (steps done, steps total); an exception raised in it stops the run.
    Raises ScenarioError for bad arguments, SimulationError when a run diverges.
    """

@overload
def simulate(scenario: Scenario, method: None = None, *, steps: Optional[int] = None, save_every: int = 1,
             threads: int = 0, progress: Optional[Progress] = None, controller: Controller,
             name: Optional[str] = None, neighbour_range: Optional[float] = None) -> Result:
    """Your own method: controller(state) returns the nominal input (N, 2) once a step; control.safety and
    control.guidance apply over it. A bad return or an exception stops the run with SimulationError naming
    the step. name: the contender name (default 'controller'); neighbour_range: default min(S, 6 sigma_c)."""

def save_run(result: Result, dir: str) -> str:
    """Writes result as `polywall run` writes a run: DIR/<result.name>/ (trajectory.npy, tracked.csv,
    series.csv, metrics.json, ...) and DIR/summary.json, which keeps the runs already saved there (of the
    same scenario). Returns the run's folder, which a contender can name as {"name": ..., "run":
    "<folder>"}. Raises ScenarioError when DIR can't be written or its summary.json is another
    scenario's."""

def sweep(path: str, *, out: Optional[str] = None, jobs: int = 0, force: bool = False,
          progress: Optional[Progress] = None) -> dict[str, object]:
    """Runs a sweep file with the engine of `polywall sweep` (the same results.csv bytes), the GIL released.

    Returns {'dir', 'results_csv', 'planned', 'found_done', 'simulated', 'diverged'}. An exception raised
    in progress is raised once the sweep has finished. Raises ScenarioError for a bad sweep file.
    """
