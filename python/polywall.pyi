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

def sweep(path: str, *, out: Optional[str] = None, jobs: int = 0, force: bool = False,
          progress: Optional[Progress] = None) -> dict[str, object]:
    """Runs a sweep file with the engine of `polywall sweep` (the same results.csv bytes), the GIL released.

    Returns {'dir', 'results_csv', 'planned', 'found_done', 'simulated', 'diverged'}. An exception raised
    in progress is raised once the sweep has finished. Raises ScenarioError for a bad sweep file.
    """
