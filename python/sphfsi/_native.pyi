"""Type stubs of the extension ``sphfsi._native`` (the Rust library's bindings)."""

from os import PathLike
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

_Path = Union[str, PathLike[str]]
_Set = Optional[Union[Mapping[str, Any], Sequence[str]]]

__version__: str

class CaseError(Exception):
    """A case that cannot run (unknown key, wrong type, impossible value, unreadable file)."""

    key: Optional[str]
    line: Optional[int]
    origin: Optional[str]

class RunError(Exception):
    """A run that stopped before its end time."""

    status: str
    time: Optional[float]
    step: Optional[int]
    out: Optional[str]

class Case:
    """A validated case: its resolved TOML text and the case it describes."""

    @staticmethod
    def load(path: _Path, set: _Set = None) -> Case: ...
    @staticmethod
    def from_toml(text: str, set: _Set = None, origin: str = "<string>") -> Case: ...
    def set(self, key: str, value: Any) -> None: ...
    def get(self, key: str) -> Any: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def to_toml(self) -> str: ...
    def check(self) -> Dict[str, Any]: ...
    @property
    def name(self) -> str: ...
    @property
    def origin(self) -> str: ...

class Particles:
    """Read-only arrays of the fluid or boundary particles, by attribute or by item."""

    ids: np.ndarray
    positions: np.ndarray
    velocities: np.ndarray
    accelerations: np.ndarray
    density: np.ndarray
    pressure: np.ndarray
    mass: np.ndarray
    normals: np.ndarray
    owners: np.ndarray
    owner_names: List[str]
    def __getitem__(self, name: str) -> np.ndarray: ...
    def keys(self) -> List[str]: ...
    def __len__(self) -> int: ...

class Body:
    """One body of a simulation: its state now and the load a program puts on it."""

    @property
    def name(self) -> str: ...
    @property
    def position(self) -> Tuple[float, float]: ...
    @property
    def angle(self) -> float: ...
    @property
    def velocity(self) -> Tuple[float, float]: ...
    @property
    def angular_velocity(self) -> float: ...
    @property
    def fluid_force(self) -> Tuple[float, float]: ...
    @property
    def fluid_torque(self) -> float: ...
    @property
    def applied_force(self) -> Tuple[float, float, float]: ...
    @property
    def mass(self) -> float: ...
    @property
    def inertia(self) -> float: ...
    @property
    def centre_of_mass(self) -> Tuple[float, float]: ...
    def apply_force(self, fx: float, fy: float, torque: float = 0.0) -> None: ...

class Simulation:
    """A case stepped from Python (nothing written to disk)."""

    def __init__(self, case: Case, threads: Optional[int] = None) -> None: ...
    def step(self) -> None: ...
    def advance(self, to: float) -> None: ...
    @property
    def time(self) -> float: ...
    @property
    def steps(self) -> int: ...
    @property
    def dt(self) -> float: ...
    @property
    def name(self) -> str: ...
    @property
    def fluid(self) -> Particles: ...
    @property
    def boundary(self) -> Particles: ...
    @property
    def bodies(self) -> Dict[str, Body]: ...
    @property
    def warnings(self) -> List[Dict[str, Any]]: ...

def run(
    case: Case,
    out: Optional[_Path] = None,
    threads: Optional[int] = None,
    progress: bool = True,
    force: bool = False,
    on_step: Optional[Callable[[Simulation], Any]] = None,
    every: int = 1,
) -> str: ...
def resume(
    dir: _Path,
    set: _Set = None,
    threads: Optional[int] = None,
    progress: bool = True,
    on_step: Optional[Callable[[Simulation], Any]] = None,
    every: int = 1,
) -> str: ...
def sweep(
    base: Union[Case, _Path],
    vary: Optional[Mapping[str, Sequence[Any]]] = None,
    set: _Set = None,
    zip: bool = False,
    out: Optional[_Path] = None,
    jobs: Optional[int] = None,
    threads: Optional[int] = None,
    progress: bool = True,
) -> str: ...
def note_signal(signal: int) -> None: ...
def list_frames(dir: _Path) -> List[Tuple[float, str]]: ...
def read_frame(path: _Path) -> Dict[str, np.ndarray]: ...
def render_frame(
    dir: _Path,
    frame: int,
    field: str = "speed",
    size: Tuple[int, int] = (960, 540),
    range: Optional[Tuple[float, float]] = None,
    arrows: bool = False,
    streamlines: bool = False,
) -> bytes: ...
