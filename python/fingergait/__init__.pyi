# Type stubs of the package fingergait (the docstrings are in __init__.py).
import os
from typing import Any, Dict, List, NamedTuple, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from .errors import InputError as InputError
from .errors import NoPlan as NoPlan
from .errors import RunError as RunError

__version__: str

PathLike = Union[str, os.PathLike[str]]

class FcResult(NamedTuple):
    force_closure: bool
    modes: List[Tuple[int, ...]]
    epsilon: float

def fc(object: str, mu: float, contacts: Sequence[float]) -> FcResult: ...
def fc_wrenches(wrenches: npt.ArrayLike) -> bool: ...
def atlas(
    object: str,
    mu: float,
    fingers: int = ...,
    res: int = ...,
    slice: Optional[float] = ...,
    threads: int = ...,
) -> npt.NDArray[np.uint8]: ...

class Scenario:
    @property
    def source(self) -> str: ...
    @property
    def yaml(self) -> str: ...
    @property
    def object(self) -> str: ...
    @property
    def mu(self) -> float: ...
    @property
    def fingers(self) -> int: ...
    @property
    def phases(self) -> int: ...
    @property
    def frames(self) -> int: ...

def load_scenario(path: PathLike) -> Scenario: ...
def scenario_from_yaml(text: str, source: str = ...) -> Scenario: ...

class Run:
    t: npt.NDArray[np.float64]
    x: npt.NDArray[np.float64]
    y: npt.NDArray[np.float64]
    theta: npt.NDArray[np.float64]
    q: npt.NDArray[np.float64]
    contact: npt.NDArray[np.bool_]
    u: npt.NDArray[np.float64]
    vt: npt.NDArray[np.float64]
    fc: npt.NDArray[np.bool_]
    modes: List[str]
    epsilon: npt.NDArray[np.float64]
    clearance: npt.NDArray[np.float64]
    residual: npt.NDArray[np.float64]
    holding_force: npt.NDArray[np.float64]
    phase: npt.NDArray[np.int64]
    kind: npt.NDArray[np.str_]
    events: List[Dict[str, Any]]
    summary: Dict[str, Any]
    failure: Optional[Dict[str, Any]]
    @property
    def scenario(self) -> Scenario: ...
    def trajectory_csv(self) -> str: ...
    def write(self, dir: PathLike, frames: bool = ..., size: Tuple[int, int] = ...) -> None: ...
    def __len__(self) -> int: ...

def run(scenario: Union[Scenario, PathLike]) -> Run: ...
def render(
    dir: PathLike,
    size: Tuple[int, int] = ...,
    frames: Optional[int] = ...,
    only: Optional[Sequence[str]] = ...,
) -> None: ...

class Plan:
    scenario: str
    stats: Dict[str, Any]
    @property
    def found(self) -> bool: ...
    def run(self) -> Run: ...

def plan(task: Union[PathLike, Dict[str, Any]]) -> Plan: ...
