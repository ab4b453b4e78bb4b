# Type stubs of the package fingergait (the docstrings are in its modules: __init__.py,
# _scenario.py, _run.py, _plan.py, _batch.py and errors.py). Only the current
# parameter names: the deprecated keywords (fc and atlas's object, atlas's slice, render and
# Run.write's dir) and Plan.found still work at run time, with a DeprecationWarning, but a
# type checker flags them.
import dataclasses
import os
from typing import Any, Dict, List, NamedTuple, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from .errors import EnvironmentFailure as EnvironmentFailure
from .errors import InputError as InputError
from .errors import NoPlan as NoPlan
from .errors import RunError as RunError

__version__: str

PathLike = Union[str, os.PathLike[str]]
Point = Tuple[float, float]
Joints = Tuple[float, float, float]

class FcResult(NamedTuple):
    force_closure: bool
    modes: List[Tuple[int, ...]]
    epsilon: float

class Shape:
    def __init__(self, spec: Union[str, Shape]) -> None: ...
    @property
    def spec(self) -> str: ...
    @property
    def max_radius(self) -> float: ...
    @property
    def perimeter(self) -> float: ...
    def point(self, u: npt.ArrayLike) -> npt.NDArray[np.float64]: ...
    def tangent(self, u: npt.ArrayLike) -> npt.NDArray[np.float64]: ...
    def normal(self, u: npt.ArrayLike) -> npt.NDArray[np.float64]: ...
    def curvature(self, u: npt.ArrayLike) -> Union[float, npt.NDArray[np.float64]]: ...
    def __eq__(self, other: object) -> bool: ...
    def __hash__(self) -> int: ...

ObjectLike = Union[str, Shape]

class FcBatchResult(NamedTuple):
    force_closure: npt.NDArray[np.bool_]
    modes: npt.NDArray[np.uint64]
    epsilon: npt.NDArray[np.float64]
    def modes_of(self, row: int) -> List[Tuple[int, ...]]: ...

def fc(obj: ObjectLike, mu: float, contacts: Sequence[float]) -> FcResult: ...
def fc_batch(
    shape: ObjectLike, mu: float, contacts: npt.ArrayLike, threads: int = ...
) -> FcBatchResult: ...
def mu_critical(obj: ObjectLike, contacts: Sequence[float]) -> float: ...
def mu_critical_batch(
    shape: ObjectLike, contacts: npt.ArrayLike, threads: int = ...
) -> npt.NDArray[np.float64]: ...
def fc_wrenches(wrenches: npt.ArrayLike) -> bool: ...
def atlas(
    obj: ObjectLike,
    mu: float,
    fingers: int = ...,
    res: int = ...,
    u3: Optional[float] = ...,
    threads: int = ...,
) -> npt.NDArray[np.uint8]: ...

@dataclasses.dataclass(frozen=True)
class RollPhase:
    kind: str
    rotation_deg: float
    center: Point
    translation: Point
    duration: float
    rolling_weight: float
    until: str

@dataclasses.dataclass(frozen=True)
class GaitPhase:
    kind: str
    finger: int
    u: Optional[float]
    phi3_deg: Optional[float]
    elbow: Optional[int]
    joints_deg: Optional[Joints]
    duration: float
    lift: float
    settle: float
    samples: int
    seed: int
    via: Tuple[Point, ...]
    via_joints_deg: Tuple[Joints, ...]

@dataclasses.dataclass(frozen=True)
class SlidePhase:
    kind: str
    finger: int
    u: float
    duration: float
    normal_force: float
    mu_kinetic: float
    rotation_deg: float
    center: Point
    translation: Point
    rolling_weight: float
    until: str
    max_holding_force: Optional[float]

Phase = Union[RollPhase, GaitPhase, SlidePhase]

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
    def phases(self) -> Tuple[Phase, ...]: ...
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
    mu_critical: npt.NDArray[np.float64]
    phase: npt.NDArray[np.int64]
    kind: npt.NDArray[np.str_]
    events: List[Dict[str, Any]]
    summary: Dict[str, Any]
    failure: Optional[Dict[str, Any]]
    @property
    def scenario(self) -> Scenario: ...
    def trajectory_csv(self) -> str: ...
    def write(
        self, path: PathLike, frames: bool = ..., size: Tuple[int, int] = ..., view: bool = ...
    ) -> None: ...
    def write_mujoco(self, out: PathLike) -> None: ...
    def __len__(self) -> int: ...

def run(scenario: Union[Scenario, PathLike]) -> Run: ...
def export_mujoco(path: PathLike, out: PathLike) -> None: ...
def sweep(
    spec_or_path: Any,
    out: Optional[PathLike] = ...,
    client: Any = ...,
    workers: Optional[int] = ...,
    resume: bool = ...,
) -> Any: ...
def view(path: PathLike, out: Optional[PathLike] = ...) -> str: ...
def render(
    path: PathLike,
    size: Tuple[int, int] = ...,
    frames: Optional[int] = ...,
    only: Optional[Sequence[str]] = ...,
) -> None: ...

class Plan:
    scenario: Scenario
    yaml: str
    stats: Dict[str, Any]
    def run(self) -> Run: ...

def plan(task: Union[PathLike, Dict[str, Any]]) -> Plan: ...
