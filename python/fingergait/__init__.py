"""fingergait: force closure, rolling manipulation and finger gaits of planar objects.

The Python face of the C++ toolkit (Chen & Burdick, ICRA 1993). Every function computes what
the command-line program ``fingergait`` computes for the same input, through the same
library calls, and hands back numpy arrays and plain Python objects that Python owns::

    import fingergait as fg
    r = fg.fc("ellipse:4,2.5", mu=0.3, contacts=[0.0, 3.14159, 1.5])
    r.force_closure, r.modes, r.epsilon          # True, [(1, 2)], 0.2075...
    a = fg.atlas("ellipse:4,2.5", mu=0.3, fingers=2, res=256)   # atlas.npy's array
    run = fg.run("scenarios/ellipse_rotate_120.yaml")
    run.t, run.theta, run.epsilon                # (T,) float64
    run.write("out/ellipse", frames=True)        # what `fingergait run` writes

Bad input raises InputError (a ValueError) with the CLI's one-line message; a failed run
raises RunError with the partial run; a task without a plan raises NoPlan. Long calls
release the GIL, and Ctrl-C stops them with KeyboardInterrupt.
"""

from __future__ import annotations

import json
import os
from typing import Any, Dict, List, NamedTuple, Optional, Sequence, Tuple, Union

import numpy as np

from . import _fingergait as _core
from .errors import InputError, NoPlan, RunError

__all__ = [
    "FcResult", "InputError", "NoPlan", "Plan", "Run", "RunError", "Scenario", "atlas", "fc",
    "fc_wrenches", "load_scenario", "plan", "render", "run", "scenario_from_yaml",
]
__version__ = "0.1.0"

PathLike = Union[str, "os.PathLike[str]"]


class FcResult(NamedTuple):
    """The force-closure test of one grasp (``fingergait fc --json``)."""

    force_closure: bool
    """Whether the contacts are force-closure (Definition 3.1, decided exactly)."""
    modes: List[Tuple[int, ...]]
    """FCGRASPID's FC contact modes: the minimal force-closure finger sets, fingers from 1."""
    epsilon: float
    """The Ferrari-Canny L1 margin, moments divided by the object's largest radius."""


def fc(object: str, mu: float, contacts: Sequence[float]) -> FcResult:
    """The force-closure verdict, FC contact modes and margin of a grasp.

    object: a SPEC (``ellipse:A,B``, ``circle:R``, ``superellipse:A,B,P``, ``points:FILE``);
    mu: the Coulomb friction coefficient (> 0); contacts: the contact parameters u_i
    (radians), 2 to 64 of them, pairwise distinct. Raises InputError for bad input.
    """
    closed, modes, eps = _core.fc(object, float(mu), [float(u) for u in contacts])
    return FcResult(bool(closed), [tuple(m) for m in modes], float(eps))


def fc_wrenches(wrenches: Any) -> bool:
    """Force closure of arbitrary planar wrenches: an (m, 3) array of rows (fx, fy, tau)
    (``fingergait fc --wrenches``). Raises InputError for another shape, no rows or a
    non-finite value."""
    return bool(_core.fc_wrenches(np.ascontiguousarray(wrenches, dtype=np.float64)))


def atlas(object: str, mu: float, fingers: int = 3, res: int = 128,
          slice: Optional[float] = None, threads: int = 0) -> np.ndarray:
    """The force-closure atlas of C_2 or C_3, the array ``fingergait atlas`` writes to
    atlas.npy (uint8, C order).

    Cell i stands for u = (i + 0.5) * 2 pi / res. fingers=2: shape (res, res), 1 where
    force-closure. fingers=3: shape (res, res, res), or (res, res) at u3 = slice; values are
    bit masks, 1: fingers {1,2} force-closure, 2: {1,3}, 4: {2,3}, 8: {1,2,3} an FC-3 mode.
    threads: 0 uses every core. The GIL is released during the sweep.
    """
    return _core.atlas(object, float(mu), int(fingers), int(res),
                       None if slice is None else float(slice), int(threads))


class Scenario:
    """A loaded and validated scenario (model, initial state and phases)."""

    def __init__(self, handle: Any) -> None:
        self._handle = handle

    @property
    def source(self) -> str:
        """The file (or name) the scenario was read from."""
        return self._handle.source

    @property
    def yaml(self) -> str:
        """The scenario fully resolved, every default written out (scenario.yaml's body)."""
        return self._handle.yaml

    @property
    def object(self) -> str:
        """The object's SPEC."""
        return self._handle.object

    @property
    def mu(self) -> float:
        """The friction coefficient."""
        return self._handle.mu

    @property
    def fingers(self) -> int:
        """The number of fingers."""
        return self._handle.fingers

    @property
    def phases(self) -> int:
        """The number of phases."""
        return self._handle.phases

    @property
    def frames(self) -> int:
        """The number of frames a run of it draws."""
        return self._handle.frames

    def __repr__(self) -> str:
        return (f"Scenario({self.source!r}: {self.object}, mu={self.mu}, "
                f"{self.fingers} fingers, {self.phases} phases)")


def load_scenario(path: PathLike) -> Scenario:
    """Reads and validates a scenario file (the format of record/scenario_yaml.h). Raises
    InputError with the loader's one-line message naming the file, line and field."""
    return Scenario(_core.load_scenario(os.fspath(path)))


def scenario_from_yaml(text: str, source: str = "<string>") -> Scenario:
    """Parses and validates scenario YAML text; ``source`` names it in messages, and a
    relative ``points:FILE`` is resolved against its directory."""
    return Scenario(_core.scenario_from_yaml(text, source))


class Run:
    """A run of a scenario: one row per accepted CVODE step of a roll and per checked sample
    of a gait path, exactly the rows of trajectory.csv. Every array is a copy that Python
    owns."""

    t: np.ndarray
    """(T,) float64, time."""
    x: np.ndarray
    """(T,) float64, the object's position x in the world."""
    y: np.ndarray
    """(T,) float64, the object's position y."""
    theta: np.ndarray
    """(T,) float64, the object's angle (rad)."""
    q: np.ndarray
    """(T, n, 3) float64, joint angles q[:, i, j] of finger i + 1, joint j + 1 (rad)."""
    contact: np.ndarray
    """(T, n) bool, finger in contact."""
    u: np.ndarray
    """(T, n) float64, the contact parameter u; NaN where the finger is not in contact."""
    vt: np.ndarray
    """(T, n) float64, the contact's slip velocity v_t (0 rolling, the slider's in a slide);
    NaN where the finger is not in contact."""
    fc: np.ndarray
    """(T,) bool, force closure of the fingers in contact."""
    modes: List[str]
    """Per row the FC contact modes as trajectory.csv writes them ("12 23")."""
    epsilon: np.ndarray
    """(T,) float64, the Ferrari-Canny L1 margin of the fingers in contact."""
    clearance: np.ndarray
    """(T,) float64, the smallest clearance between bodies that must not touch."""
    residual: np.ndarray
    """(T,) float64, the contact constraint residual."""
    holding_force: np.ndarray
    """(T,) float64, a slide row's holding force (the holders' least total normal force
    against the slider's wrench; inf when they are not force-closure); NaN in other rows."""
    phase: np.ndarray
    """(T,) int64, the phase (0-based)."""
    kind: np.ndarray
    """(T,) str, "roll", "gait" or "slide"."""
    events: List[Dict[str, Any]]
    """The events, each {"t", "phase", "cause"}."""
    summary: Dict[str, Any]
    """summary.json's dict (the keys of record/summary.h)."""
    failure: Optional[Dict[str, Any]]
    """None, or {"kind", "t", "phase", "cause"} of a run that stopped early."""

    def __init__(self, handle: Any) -> None:
        self._handle = handle
        arrays = handle.arrays()
        self.t = arrays["t"]
        self.x = arrays["x"]
        self.y = arrays["y"]
        self.theta = arrays["theta"]
        self.q = arrays["q"]
        self.contact = arrays["contact"]
        self.u = arrays["u"]
        self.vt = arrays["vt"]
        self.fc = arrays["fc"]
        self.modes = arrays["modes"]
        self.epsilon = arrays["epsilon"]
        self.clearance = arrays["clearance"]
        self.residual = arrays["residual"]
        self.holding_force = arrays["holding_force"]
        self.phase = arrays["phase"]
        self.kind = np.array(["roll", "gait", "slide"])[arrays["kind"]]
        self.events = handle.events()
        self.summary = json.loads(handle.summary_json())
        f = handle.failure()
        self.failure = (None if f is None else
                        {"kind": f[0], "t": f[1], "phase": f[2], "cause": f[3]})

    @property
    def scenario(self) -> Scenario:
        """The scenario that ran."""
        return Scenario(self._handle.scenario())

    def trajectory_csv(self) -> str:
        """trajectory.csv's text, byte for byte what ``fingergait run`` writes."""
        return self._handle.trajectory_csv()

    def write(self, dir: PathLike, frames: bool = True,
              size: Tuple[int, int] = (960, 720)) -> None:
        """Writes what ``fingergait run SCENARIO --out DIR`` writes: trajectory.csv,
        summary.json and scenario.yaml and, with ``frames`` (and a run that was not
        interrupted), frames/frame_0001.png ..., contact_sheet.png and for three fingers
        cspace.png, at ``size`` (width, height). Staged beside DIR and moved in complete."""
        width, height = size
        self._handle.write(os.fspath(dir), bool(frames), int(width), int(height))

    def __len__(self) -> int:
        return int(self.t.shape[0])

    def __repr__(self) -> str:
        state = "ok" if self.failure is None else f"failed ({self.failure['kind']})"
        return f"Run({len(self)} rows, {len(self.summary['phases'])} phases, {state})"


def _run_from_handle(handle: Any) -> Run:
    result = Run(handle)
    f = result.failure
    if f is not None:
        raise RunError(
            f"run failed at t = {f['t']!r} in phase {f['phase']} ({f['kind']}): {f['cause']}",
            f["kind"], f["t"], f["phase"], f["cause"], result)
    return result


def run(scenario: Union[Scenario, PathLike]) -> Run:
    """Simulates a scenario (a Scenario, or the path of a scenario file) as ``fingergait
    run`` does. Raises RunError (with the partial run) when the run fails, InputError for a
    scenario that cannot be loaded, KeyboardInterrupt on Ctrl-C (within a step). The GIL is
    released during the run."""
    sc = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
    return _run_from_handle(_core.run(sc._handle))


def render(dir: PathLike, size: Tuple[int, int] = (960, 720), frames: Optional[int] = None,
           only: Optional[Sequence[str]] = None) -> None:
    """Draws the frames, the contact sheet and cspace.png of a run directory again from its
    scenario.yaml and trajectory.csv, as ``fingergait render DIR`` does: ``size`` (width,
    height), ``frames`` the number of frames (default: the run's), ``only`` a subset of
    "frames", "sheet", "cspace". Staged beside DIR and moved in complete."""
    chosen = {"frames", "sheet", "cspace"} if only is None else set(only)
    unknown = chosen - {"frames", "sheet", "cspace"}
    if unknown:
        raise InputError(f"only: expected frames, sheet or cspace, got {sorted(unknown)[0]!r}")
    width, height = size
    _core.render(os.fspath(dir), int(width), int(height),
                 None if frames is None else int(frames),
                 "frames" in chosen, "sheet" in chosen, "cspace" in chosen)


class Plan:
    """A plan found for a task: ``scenario``, the plan as scenario YAML text (plan.yaml, which
    ``fingergait run`` replays), and ``stats``, plan.json's dict."""

    scenario: str
    """The plan as scenario YAML text, plan.yaml's (its comment header included)."""
    stats: Dict[str, Any]
    """plan.json's dict: found, rotation, stages, rolls, gaits, slides, min_epsilon, ..."""

    def __init__(self, scenario: str, stats: Dict[str, Any], source: str) -> None:
        self.scenario = scenario
        self.stats = stats
        self._source = source

    @property
    def found(self) -> bool:
        """Always True (a task without a plan raises NoPlan)."""
        return bool(self.stats["found"])

    def run(self) -> Run:
        """Runs the plan, as ``fingergait plan`` does after the search: the plan read back
        from its YAML text."""
        return run(scenario_from_yaml(self.scenario, self._source))

    def __repr__(self) -> str:
        s = self.stats
        n = s.get("slides", 0)
        slides = f", {n} slide" + ("s" if n > 1 else "") if n else ""
        return f"Plan({s['stages']} stages, {s['rolls']} rolls, {s['gaits']} gaits{slides})"


def plan(task: Union[PathLike, Dict[str, Any]]) -> Plan:
    """Plans rolls and finger gaits that reach a task's goal (``fingergait plan``): ``task``
    a task file's path or a dict of the same keys (sim/scenario.h: Task). Raises NoPlan when
    no plan is found, InputError for a bad task, KeyboardInterrupt on Ctrl-C. The GIL is
    released during the search."""
    if isinstance(task, dict):
        source = "<task>"
        found, yaml, stats_json, blocked_by = _core.plan_text(json.dumps(task), source)
    else:
        source = os.fspath(task)
        found, yaml, stats_json, blocked_by = _core.plan_file(source)
    stats = json.loads(stats_json)
    if not found:
        raise NoPlan(blocked_by, yaml, stats)
    return Plan(yaml, stats, os.path.join(os.path.dirname(source), "plan.yaml"))
