"""fingergait: force closure, rolling manipulation and finger gaits of planar objects.

The Python face of the C++ toolkit (Chen & Burdick, ICRA 1993). Every function computes what
the command-line program ``fingergait`` computes for the same input, through the same
library calls, and hands back numpy arrays and plain Python objects that Python owns::

    import fingergait as fg
    r = fg.fc("ellipse:4,2.5", mu=0.3, contacts=[0.0, 3.14159, 1.5])
    r.force_closure, r.modes, r.epsilon          # True, [(1, 2)], 0.2075...
    a = fg.atlas("ellipse:4,2.5", mu=0.3, fingers=2, res=256)   # atlas.npy's array
    s = fg.Shape("ellipse:4,2.5")                # parsed once, usable wherever a SPEC is
    u = np.random.default_rng(0).uniform(0, 2 * np.pi, (10**6, 3))
    fg.fc_batch(s, 0.3, u).force_closure         # (10**6,) bool, fc of every row, threaded
    fg.mu_critical_batch(s, u)                   # (10**6,) the least mu of each row
    sc = fg.load_scenario("scenarios/ellipse_rotate_120.yaml")
    sc.phases[0]                                 # RollPhase(kind='roll', rotation_deg=24.0, ...)
    run = fg.run(sc)
    run.t, run.theta, run.epsilon                # (T,) float64
    run.write("out/ellipse", frames=True)        # what `fingergait run` writes

Bad input raises InputError (a ValueError) with the CLI's one-line message; a failed run
raises RunError with the partial run; a task without a plan raises NoPlan; the machine failing
the call (no OpenGL context, a full disk) raises EnvironmentFailure (an OSError). Long calls
release the GIL, and Ctrl-C stops them with KeyboardInterrupt.

No parameter is named after a Python builtin. The former names that were (``object``,
``slice``, ``dir``) are still accepted as keywords, with a DeprecationWarning:
``fc(object=...)`` is ``fc(obj=...)``, ``atlas(slice=...)`` is ``atlas(u3=...)``,
``render(dir=...)`` and ``Run.write(dir=...)`` are ``path=...``.
"""

from __future__ import annotations

import dataclasses
import functools
import json
import math
import os
import warnings
from typing import (Any, Callable, Dict, List, NamedTuple, Optional, Sequence, Tuple, TypeVar,
                    Union)

import numpy as np

from . import _fingergait as _core
from ._batch import (FcBatchResult, ObjectLike, Shape, _object, fc_batch, mu_critical,
                     mu_critical_batch)
from .errors import EnvironmentFailure, InputError, NoPlan, RunError

__all__ = [
    "EnvironmentFailure", "FcResult", "GaitPhase", "InputError", "NoPlan", "Plan", "RollPhase",
    "Run", "RunError",
    "Scenario", "SlidePhase", "atlas", "export_mujoco", "fc", "fc_wrenches", "load_scenario",
    "plan", "render", "run", "scenario_from_yaml", "sweep", "view",
    # batch queries from numpy (_batch.py)
    "FcBatchResult", "Shape", "fc_batch", "mu_critical", "mu_critical_batch",
]
__version__ = "0.1.0"

PathLike = Union[str, "os.PathLike[str]"]
_F = TypeVar("_F", bound=Callable[..., Any])


def _renamed_keywords(**renames: str) -> Callable[[_F], _F]:
    """Accepts each old keyword name (renames: old=new) with a DeprecationWarning, as the new
    one; both at once is a TypeError. The signature (inspect, help) shows the new names."""
    def decorate(func: _F) -> _F:
        @functools.wraps(func)
        def wrapper(*args: Any, **kwargs: Any) -> Any:
            for old, new in renames.items():
                if old in kwargs:
                    if new in kwargs:
                        raise TypeError(f"{func.__qualname__}() got both {new!r} and its "
                                        f"deprecated name {old!r}")
                    warnings.warn(f"{func.__qualname__}(): the keyword {old!r} is deprecated, "
                                  f"use {new!r}", DeprecationWarning, stacklevel=2)
                    kwargs[new] = kwargs.pop(old)
            return func(*args, **kwargs)
        wrapper._renamed_keywords = dict(renames)  # type: ignore[attr-defined]
        return wrapper  # type: ignore[return-value]
    return decorate


class FcResult(NamedTuple):
    """The force-closure test of one grasp, as ``fingergait fc --json`` reports it.

    A named tuple ``(force_closure, modes, epsilon)``, returned by :func:`fc`.

    Attributes
    ----------
    force_closure : bool
        Whether the contacts are force-closure (Definition 3.1, decided exactly).
    modes : list of tuple of int
        FCGRASPID's FC contact modes: the minimal force-closure finger sets, fingers
        numbered from 1; empty when not force-closure.
    epsilon : float
        The Ferrari-Canny L1 margin, moments divided by the object's largest radius.

    Examples
    --------
    >>> r = fg.fc("ellipse:4,2.5", mu=0.3, contacts=[0.0, 3.14159, 1.5])
    >>> r.force_closure, r.modes
    (True, [(1, 2)])
    >>> closed, modes, eps = r
    """

    force_closure: bool
    """Whether the contacts are force-closure (Definition 3.1, decided exactly)."""
    modes: List[Tuple[int, ...]]
    """FCGRASPID's FC contact modes: the minimal force-closure finger sets, fingers from 1."""
    epsilon: float
    """The Ferrari-Canny L1 margin, moments divided by the object's largest radius."""


@_renamed_keywords(object="obj")
def fc(obj: Union[str, Shape], mu: float, contacts: Sequence[float]) -> FcResult:
    """The force-closure verdict, FC contact modes and margin of a grasp.

    What ``fingergait fc --object OBJ --mu MU --contacts U1,U2,... --json`` prints.

    Parameters
    ----------
    obj : str or Shape
        The object, a SPEC: ``ellipse:A,B``, ``circle:R``, ``superellipse:A,B,P`` or
        ``points:FILE``, or a :class:`Shape` (parsed once: most of a call's cost with a SPEC
        is its parse). (Formerly ``object``, still accepted as a keyword with a
        DeprecationWarning.)
    mu : float
        The Coulomb friction coefficient, in (0, 1e6].
    contacts : sequence of float
        The contact parameters u_i (radians), 2 to 64 of them, pairwise distinct.

    Returns
    -------
    FcResult
        ``(force_closure, modes, epsilon)``.

    Raises
    ------
    InputError
        For a malformed SPEC, a bad ``mu``, fewer than 2 or more than 64 contacts, a
        non-finite or repeated contact, with the CLI's message.

    Examples
    --------
    >>> r = fg.fc("ellipse:4,2.5", mu=0.3, contacts=[0.0, 3.14159, 1.5])
    >>> r.force_closure, r.modes, r.epsilon
    (True, [(1, 2)], 0.20751195121808486)
    """
    closed, modes, eps = _core.fc(_object(obj), float(mu), [float(u) for u in contacts])
    return FcResult(bool(closed), [tuple(m) for m in modes], float(eps))


def fc_wrenches(wrenches: Any) -> bool:
    """Force closure of arbitrary planar wrenches, decided exactly.

    What ``fingergait fc --wrenches FILE`` prints: whether the wrenches positively span R^3.

    Parameters
    ----------
    wrenches : array_like, shape (m, 3)
        The wrenches, one a row ``(fx, fy, tau)``; any float array or nested sequence.

    Returns
    -------
    bool
        True when the wrenches are force-closure.

    Raises
    ------
    InputError
        For another shape, no rows or a non-finite value.

    Examples
    --------
    >>> import numpy as np
    >>> fg.fc_wrenches(np.vstack([np.eye(3), -np.eye(3)]))
    True
    >>> fg.fc_wrenches(np.eye(3))
    False
    """
    return bool(_core.fc_wrenches(np.ascontiguousarray(wrenches, dtype=np.float64)))


@_renamed_keywords(object="obj", slice="u3")
def atlas(obj: Union[str, Shape], mu: float, fingers: int = 3, res: int = 128,
          u3: Optional[float] = None, threads: int = 0) -> np.ndarray:
    """The force-closure atlas of C_2 or C_3, the array ``fingergait atlas`` writes.

    Cell i stands for u = (i + 0.5) * 2 pi / res. The GIL is released during the sweep, and
    Ctrl-C stops it (KeyboardInterrupt).

    Parameters
    ----------
    obj : str or Shape
        The object, a SPEC or a :class:`Shape` (as for :func:`fc`). (Formerly ``object``, still accepted as a
        keyword with a DeprecationWarning.)
    mu : float
        The Coulomb friction coefficient, in (0, 1e6].
    fingers : int, default 3
        2 for a map of C_2, 3 for the volume of C_3 (or a slice of it).
    res : int, default 128
        Cells per axis.
    u3 : float, optional
        With ``fingers=3``: only the slice at the third finger's u = u3 (radians), a
        (res, res) array (``fingergait atlas --slice U3``). (Formerly ``slice``, still
        accepted as a keyword with a DeprecationWarning.)
    threads : int, default 0
        Worker threads; 0 uses every core. The result does not depend on it.

    Returns
    -------
    numpy.ndarray of uint8, C order
        ``fingers=2``: shape (res, res), 1 where force-closure. ``fingers=3``: shape
        (res, res, res), or (res, res) with ``u3``; values are bit masks, 1: fingers {1,2}
        force-closure, 2: {1,3}, 4: {2,3}, 8: {1,2,3} an FC-3 mode. atlas.npy's array.

    Raises
    ------
    InputError
        For a malformed SPEC, a bad ``mu``, ``fingers`` other than 2 or 3, a ``res`` out of
        range, ``u3`` with two fingers or not finite, a negative ``threads``.
    KeyboardInterrupt
        On Ctrl-C during the sweep.

    Examples
    --------
    >>> a = fg.atlas("ellipse:4,2.5", mu=0.3, fingers=2, res=64)
    >>> a.shape, a.dtype
    ((64, 64), dtype('uint8'))
    >>> s = fg.atlas("ellipse:4,2.5", mu=0.3, fingers=3, res=64, u3=1.5)   # (64, 64)
    """
    return _core.atlas(_object(obj), float(mu), int(fingers), int(res),
                       None if u3 is None else float(u3), int(threads))


# ---- phases ----

Point = Tuple[float, float]
Joints = Tuple[float, float, float]


@dataclasses.dataclass(frozen=True)
class RollPhase:
    """A roll phase of a scenario (the YAML ``- roll: {...}``), read-only.

    The object turns by ``rotation_deg`` about ``center`` and translates by ``translation``
    over ``duration``, the touching fingers rolling on it without slipping (sim/scenario.h:
    RollPhase). The fields are the YAML keys of record/scenario_yaml.h, with every default
    filled in, angles in degrees as the file gives them.

    Attributes
    ----------
    kind : str
        ``"roll"``.
    rotation_deg : float
        The object's rotation, degrees (signed).
    center : tuple of float
        ``(x, y)``, the centre of the rotation in the world.
    translation : tuple of float
        ``(x, y)``, the object's translation.
    duration : float
        Seconds, > 0.
    rolling_weight : float
        The penalty on rolling in the redundancy resolution, >= 0.
    until : str
        ``"end"`` (the motion must be completed) or ``"event"`` (stops at its first event).

    Examples
    --------
    >>> sc = fg.load_scenario("scenarios/ellipse_rotate_120.yaml")
    >>> sc.phases[0]
    RollPhase(kind='roll', rotation_deg=24.0, center=(0.0, 0.0), translation=(0.0, 0.0), duration=1.0, rolling_weight=3.0, until='end')
    >>> dataclasses.asdict(sc.phases[0])["rotation_deg"]
    24.0
    """

    kind: str
    rotation_deg: float
    center: Point
    translation: Point
    duration: float
    rolling_weight: float
    until: str


@dataclasses.dataclass(frozen=True)
class GaitPhase:
    """A gait phase of a scenario (the YAML ``- gait: {...}``), read-only.

    One finger lifts, moves through free space and is put down at contact ``u`` (or parked
    at ``joints_deg`` when ``u`` is None) (sim/scenario.h: GaitPhase). The fields are the
    YAML keys of record/scenario_yaml.h, with every default filled in.

    Attributes
    ----------
    kind : str
        ``"gait"``.
    finger : int
        The finger, numbered from 1.
    u : float or None
        The new contact's parameter (radians); None: the finger is parked at ``joints_deg``.
    phi3_deg : float or None
        Link 3's angle in the world at the new contact, degrees; None where the engine
        chooses it (left out of the file) and when parked.
    elbow : int or None
        +1 or -1; None where the engine chooses it and when parked.
    joints_deg : tuple of float or None
        ``(q1, q2, q3)`` degrees, where a parked finger goes; None for a contact.
    duration : float
        Seconds, > 0.
    lift : float
        How far the tip backs off along the normal first, >= 0.
    settle : float
        Seconds the hand stays at rest after the finger arrives, >= 0.
    samples : int
        Checked samples per path segment.
    seed : int
        The transfer path planner's seed.
    via : tuple of tuple of float
        Waypoints ``(x, y)`` of the transfer in the object frame; empty when none.
    via_joints_deg : tuple of tuple of float
        Waypoint postures ``(q1, q2, q3)`` in degrees; empty when none.

    Examples
    --------
    >>> sc = fg.load_scenario("scenarios/ellipse_rotate_120.yaml")
    >>> g = sc.phases[1]
    >>> g.kind, g.finger, g.u, g.elbow, g.samples
    ('gait', 3, 1.2740903539558606, 1, 20)
    >>> sc.phases[3].u, sc.phases[3].joints_deg
    (None, (-60.0, 140.0, 80.0))
    """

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
    """A slide phase of a scenario (the YAML ``- slide: {...}``), read-only.

    One finger slides on the object to contact ``u`` while the others hold it and roll, the
    object following ``rotation_deg``, ``center`` and ``translation`` as in a roll
    (sim/scenario.h: SlidePhase, section 7.4). The fields are the YAML keys of
    record/scenario_yaml.h, with every default filled in.

    Attributes
    ----------
    kind : str
        ``"slide"``.
    finger : int
        The slider, numbered from 1.
    u : float
        The slider's final contact parameter (radians).
    duration : float
        Seconds, > 0.
    normal_force : float
        The slider's normal force, >= 0.
    mu_kinetic : float
        The kinetic friction coefficient (the scenario's mu unless given).
    rotation_deg : float
        The object's rotation, degrees.
    center : tuple of float
        ``(x, y)``, the centre of the rotation.
    translation : tuple of float
        ``(x, y)``, the object's translation.
    rolling_weight : float
        The penalty on the slider tip's rotation relative to the object, >= 0.
    until : str
        ``"end"`` or ``"event"``, as a roll's.
    max_holding_force : float or None
        The bound on the holders' force; None: not bounded.

    Examples
    --------
    >>> sc = fg.load_scenario("scenarios/ellipse_slide.yaml")
    >>> s = sc.phases[2]
    >>> s.kind, s.finger, s.u, s.duration, s.rolling_weight, s.mu_kinetic
    ('slide', 1, 1.7976891295541595, 0.5, 10.0, 0.3)
    """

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
_PHASE_TYPES = {"roll": RollPhase, "gait": GaitPhase, "slide": SlidePhase}


def _phase(fields: Dict[str, Any]) -> Phase:
    return _PHASE_TYPES[fields["kind"]](**fields)  # type: ignore[no-any-return]


# ---- scenarios ----

class Scenario:
    """A loaded and validated scenario: the model, the initial state and the phases.

    Made by :func:`load_scenario` and :func:`scenario_from_yaml`; ``Run.scenario`` and
    ``Plan.scenario`` are Scenarios too. Immutable; its properties are read-only.

    Attributes
    ----------
    source : str
        The file (or name) it was read from.
    yaml : str
        The scenario fully resolved, every default written out (scenario.yaml's text).
    object : str
        The object's SPEC (the YAML key ``object``).
    mu : float
        The friction coefficient.
    fingers : int
        The number of fingers.
    phases : tuple of RollPhase, GaitPhase or SlidePhase
        The phases in order (formerly their number, now ``len(phases)``).
    frames : int
        The number of frames a run of it draws.

    Examples
    --------
    >>> sc = fg.load_scenario("scenarios/ellipse_slide.yaml")
    >>> sc.object, sc.mu, sc.fingers, len(sc.phases)
    ('ellipse:4,2.5', 0.3, 3, 5)
    >>> [p.kind for p in sc.phases]
    ['roll', 'gait', 'slide', 'gait', 'roll']
    """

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
        """The object's SPEC (the YAML key ``object``)."""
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
    def phases(self) -> Tuple[Phase, ...]:
        """The phases in order: a tuple of RollPhase, GaitPhase and SlidePhase, each a frozen
        dataclass of its kind and its fields named by the YAML keys, every default filled
        in (``dataclasses.asdict`` gives a dict). Formerly this was the number of phases, now
        ``len(scenario.phases)``."""
        return tuple(_phase(d) for d in self._handle.phases)

    @property
    def frames(self) -> int:
        """The number of frames a run of it draws."""
        return self._handle.frames

    def __repr__(self) -> str:
        return (f"Scenario({self.source!r}: {self.object}, mu={self.mu}, "
                f"{self.fingers} fingers, {len(self._handle.phases)} phases)")


def load_scenario(path: PathLike) -> Scenario:
    """Reads and validates a scenario file.

    The format of record/scenario_yaml.h, checked as ``fingergait run`` checks it
    (reach and the initial state's interference included).

    Parameters
    ----------
    path : str or os.PathLike
        The scenario file; a relative ``points:FILE`` in it is relative to its directory.

    Returns
    -------
    Scenario
        The scenario, ready for :func:`run`.

    Raises
    ------
    InputError
        For a file that cannot be read or is not a valid scenario, with the loader's
        one-line message naming the file, line and field.

    Examples
    --------
    >>> sc = fg.load_scenario("scenarios/ellipse_rotate_120.yaml")
    >>> len(sc.phases), sc.phases[0].kind
    (17, 'roll')
    """
    return Scenario(_core.load_scenario(os.fspath(path)))


def scenario_from_yaml(text: str, source: str = "<string>") -> Scenario:
    """Parses and validates scenario YAML text.

    Parameters
    ----------
    text : str
        The scenario, in the format of a scenario file.
    source : str, default "<string>"
        Its name in messages; a relative ``points:FILE`` is resolved against its directory.

    Returns
    -------
    Scenario
        The scenario, ready for :func:`run`.

    Raises
    ------
    InputError
        For text that is not a valid scenario, with the loader's one-line message.

    Examples
    --------
    >>> sc = fg.load_scenario("scenarios/circle_roll.yaml")
    >>> again = fg.scenario_from_yaml(sc.yaml, "again.yaml")
    >>> again.yaml == sc.yaml
    True
    """
    return Scenario(_core.scenario_from_yaml(text, source))


# ---- runs ----

class Run:
    """A run of a scenario, the rows of trajectory.csv as arrays.

    One row per accepted CVODE step of a roll or a slide and per checked sample of a gait
    path, exactly the rows of trajectory.csv. Every array is a copy that Python owns. Made by
    :func:`run` and :meth:`Plan.run`; a failed run's partial Run is ``RunError.run``.

    Attributes
    ----------
    t, x, y, theta : numpy.ndarray of float64, shape (T,)
        Time, the object's position and angle (rad) in the world.
    q : numpy.ndarray of float64, shape (T, n, 3)
        Joint angles, ``q[:, i, j]`` of finger i + 1, joint j + 1 (rad).
    contact : numpy.ndarray of bool, shape (T, n)
        Finger in contact.
    u, vt : numpy.ndarray of float64, shape (T, n)
        The contact parameter and slip velocity; NaN where the finger is not in contact.
    fc : numpy.ndarray of bool, shape (T,)
        Force closure of the fingers in contact.
    modes : list of str
        Per row the FC contact modes as trajectory.csv writes them (``"12 23"``).
    epsilon, clearance, residual, holding_force : numpy.ndarray of float64, shape (T,)
        The margin, the smallest clearance, the constraint residual, a slide row's holding
        force (NaN in other rows).
    mu_critical : numpy.ndarray of float64, shape (T,)
        The least friction coefficient at which the row's contacts (a slide's holders) are
        force-closure; inf where none is.
    phase : numpy.ndarray of int64, shape (T,)
        The phase (0-based).
    kind : numpy.ndarray of str, shape (T,)
        ``"roll"``, ``"gait"`` or ``"slide"``.
    events : list of dict
        The events, each ``{"t", "phase", "cause"}``.
    summary : dict
        summary.json's dict.
    failure : dict or None
        None for a run that completed; ``{"kind", "t", "phase", "cause"}`` for the partial
        run of a RunError.
    scenario : Scenario
        The scenario that ran.

    Examples
    --------
    >>> run = fg.run("scenarios/ellipse_rotate_120.yaml")
    >>> round(float(np.degrees(run.theta[-1])), 6)
    120.0
    >>> run.q.shape[1:], run.failure, run.scenario.fingers
    ((3, 3), None, 3)
    """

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
    mu_critical: np.ndarray
    """(T,) float64, the least μ at which the row's contacts (a slide's holders) are
    force-closure (core/friction_margin.h); inf where no μ makes them so."""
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
        self.mu_critical = arrays["mu_critical"]
        self.phase = arrays["phase"]
        self.kind = np.array(["roll", "gait", "slide"])[arrays["kind"]]
        self.events = handle.events()
        self.summary = json.loads(handle.summary_json())
        f = handle.failure()
        self.failure = (None if f is None else
                        {"kind": f[0], "t": f[1], "phase": f[2], "cause": f[3]})

    @property
    def scenario(self) -> Scenario:
        """The scenario that ran (the type of ``Plan.scenario``)."""
        return Scenario(self._handle.scenario())

    def trajectory_csv(self) -> str:
        """trajectory.csv's text.

        Returns
        -------
        str
            Byte for byte what ``fingergait run`` writes for the same scenario.

        Examples
        --------
        >>> run = fg.run("scenarios/circle_roll.yaml")
        >>> run.trajectory_csv().splitlines()[0].split(",")[:4]
        ['t', 'phase', 'kind', 'x']
        """
        return self._handle.trajectory_csv()

    @_renamed_keywords(dir="path")
    def write(self, path: PathLike, frames: bool = True,
              size: Tuple[int, int] = (960, 720), view: bool = True) -> None:
        """Writes the run's directory, what ``fingergait run SCENARIO --out PATH`` writes.

        trajectory.csv, summary.json and scenario.yaml and, with ``frames`` (and a run that
        was not interrupted), frames/frame_0001.png ..., contact_sheet.png and for three
        fingers cspace.png; with ``view``, view.html (see :func:`view`). Staged beside
        ``path`` and moved in complete; the GIL is released.

        Parameters
        ----------
        path : str or os.PathLike
            The directory to write (replaced if it exists). (Formerly ``dir``, still accepted
            as a keyword with a DeprecationWarning.)
        frames : bool, default True
            Draw the frames and figures too.
        size : tuple of int, default (960, 720)
            ``(width, height)`` of the frames in pixels.
        view : bool, default True
            Write view.html, the page that plays the run (``fingergait run``'s, unless
            ``--no-view``).

        Returns
        -------
        None

        Raises
        ------
        InputError
            When ``path`` exists and is not a directory, or a file cannot be written.
        KeyboardInterrupt
            On Ctrl-C while drawing; ``path`` is then left as it was.

        Examples
        --------
        >>> run = fg.run("scenarios/circle_roll.yaml")
        >>> run.write("out/circle", frames=False)   # trajectory.csv, ..., view.html
        >>> sorted(os.listdir("out/circle"))
        ['scenario.yaml', 'summary.json', 'trajectory.csv', 'view.html']
        """
        width, height = size
        self._handle.write(os.fspath(path), bool(frames), int(width), int(height), bool(view))

    def write_mujoco(self, out: PathLike) -> None:
        """Writes the run as a MuJoCo model and control sequence, as ``--mujoco OUT`` does.

        ``out/model.xml`` (the planar scene in MJCF, with the replay protocol in its first
        comment) and ``out/ctrl.csv`` (the joint targets over time); byte for byte what
        ``fingergait run SCENARIO --mujoco OUT`` writes. Staged beside ``out``; the GIL is
        released. The README's "MuJoCo" section gives the protocol.

        Parameters
        ----------
        out : str or os.PathLike
            The directory to write (its model.xml and ctrl.csv replaced).

        Returns
        -------
        None

        Raises
        ------
        InputError
            When ``out`` exists and is not a directory, or cannot be written.

        Examples
        --------
        >>> run = fg.run("scenarios/ellipse_rotate_120.yaml")
        >>> run.write_mujoco("out/mujoco")   # model.xml, ctrl.csv
        """
        _core.write_mujoco(self._handle, os.fspath(out))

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
    """Simulates a scenario, as ``fingergait run`` does.

    The GIL is released during the run.

    Parameters
    ----------
    scenario : Scenario, str or os.PathLike
        A Scenario, or the path of a scenario file (loaded with :func:`load_scenario`).

    Returns
    -------
    Run
        The completed run (its ``failure`` is None).

    Raises
    ------
    RunError
        When the run fails (the CLI's exit 3), with the partial run as ``.run``.
    InputError
        For a scenario file that cannot be loaded.
    KeyboardInterrupt
        On Ctrl-C, within a step.

    Examples
    --------
    >>> run = fg.run("scenarios/ellipse_rotate_120.yaml")
    >>> len(run) > 100, bool(run.fc.all()), run.failure
    (True, True, None)
    """
    sc = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
    return _run_from_handle(_core.run(sc._handle))


def export_mujoco(path: PathLike, out: PathLike) -> None:
    """Writes a run directory as a MuJoCo model and control sequence, as ``fingergait export``.

    ``out/model.xml`` and ``out/ctrl.csv`` from the directory's scenario.yaml and
    trajectory.csv, what ``fingergait export PATH --mujoco OUT`` writes. Staged beside
    ``out``; the GIL is released.

    Parameters
    ----------
    path : str or os.PathLike
        A run directory (written by :meth:`Run.write`, ``fingergait run`` or ``plan``).
    out : str or os.PathLike
        The directory to write.

    Returns
    -------
    None

    Raises
    ------
    InputError
        For a directory without its scenario.yaml or trajectory.csv, files that disagree, or
        an ``out`` that cannot be written; ``out`` is then left as it was.

    Examples
    --------
    >>> fg.run("scenarios/ellipse_slide.yaml").write("out/slide", frames=False)
    >>> fg.export_mujoco("out/slide", "out/slide_mujoco")   # model.xml, ctrl.csv
    """
    _core.export_mujoco(os.fspath(path), os.fspath(out))


def view(path: PathLike, out: Optional[PathLike] = None) -> str:
    """Writes the page that plays a run directory in a browser, as ``fingergait view``.

    One self-contained HTML file (its data and script inline, no network request; it works
    from ``file://``): the scene as the frames draw it, play/pause and speed, a timeline of
    the phases (and, with the directory's plan.json, the plan's stages), epsilon, the
    clearance and a load's grip force, the contacts' path in C3 and a readout of each row.
    ``view.html#t=4.231`` opens at that time, ``#row=N`` at row N. From the directory's
    scenario.yaml and trajectory.csv; written atomically; the GIL is released.

    Parameters
    ----------
    path : str or os.PathLike
        A run directory (written by :meth:`Run.write`, ``fingergait run`` or ``plan``).
    out : str or os.PathLike, optional
        The file to write; default ``path/view.html``.

    Returns
    -------
    str
        The path of the page written.

    Raises
    ------
    InputError
        For a directory without its scenario.yaml or trajectory.csv, files that disagree, a
        bad plan.json, or an ``out`` that cannot be written; nothing is then written.

    Examples
    --------
    >>> fg.run("scenarios/circle_roll.yaml").write("out/circle_v", frames=False, view=False)
    >>> page = fg.view("out/circle_v")
    >>> os.path.basename(page), open(page, encoding="utf-8").read(15)
    ('view.html', '<!DOCTYPE html>')
    """
    return str(_core.view(os.fspath(path), "" if out is None else os.fspath(out)))


def sweep(spec_or_path: Any, out: Optional[PathLike] = None, client: Any = None,
          workers: Optional[int] = None, resume: bool = False) -> Any:
    """Plans, runs or tests every point of a sweep, on Dask (``fingergait sweep``).

    The sweep file's format, the outputs and what a sweep survives are in the README's
    "Sweeps" section and ``fingergait/_sweep/``.

    Parameters
    ----------
    spec_or_path : dict, str or os.PathLike
        A sweep spec (the sweep file's map) or the path of a sweep file.
    out : str or os.PathLike, optional
        The directory to write (results.csv, sweep.json, sweep.png, points/ID/); none: the
        results are only returned.
    client : distributed.Client, optional
        The Dask client to run the points on; none: an embedded LocalCluster of ``workers``
        processes on 127.0.0.1, one thread each (started as Dask is configured to, spawn by
        default; ``fingergait sweep`` forks them), or with ``workers=0`` the points one
        after the other in this process.
    workers : int, optional
        The embedded cluster's worker processes (default: the cores).
    resume : bool, default False
        Skip the points already in ``out``.

    Returns
    -------
    pandas.DataFrame or list of dict
        One row per point, in point order, with results.csv's columns (a DataFrame where
        pandas is installed).

    Raises
    ------
    InputError
        For a sweep file that is wrong as a whole (the CLI's exit 2).
    KeyboardInterrupt
        For Ctrl-C (the CLI's exit 130): every point finished by then is in ``out``, whole,
        and ``resume=True`` runs the rest.

    Examples
    --------
    >>> table = fg.sweep({"task": "scenarios/tasks/disk_three_fingers_90.yaml",
    ...                   "axes": [{"path": "mu", "values": [0.7, 1.0]}]}, workers=0)
    >>> list(table["outcome"])
    ['planned', 'planned']
    """
    from . import _sweep
    try:
        table = _sweep.sweep(spec_or_path, out=out, client=client, workers=workers,
                             resume=resume)
    except _sweep.SweepError as e:
        raise InputError(str(e)) from None
    return _sweep.frame(table)


_FIGURES = ("frames", "sheet", "cspace")


@_renamed_keywords(dir="path")
def render(path: PathLike, size: Tuple[int, int] = (960, 720), frames: Optional[int] = None,
           only: Optional[Sequence[str]] = None) -> None:
    """Draws the figures of a run directory again, as ``fingergait render`` does.

    The frames, the contact sheet and cspace.png, from the directory's scenario.yaml and
    trajectory.csv. Staged beside the directory and moved in complete; the GIL is released.

    Parameters
    ----------
    path : str or os.PathLike
        A run directory (written by :meth:`Run.write` or ``fingergait run``). (Formerly
        ``dir``, still accepted as a keyword with a DeprecationWarning.)
    size : tuple of int, default (960, 720)
        ``(width, height)`` in pixels.
    frames : int, optional
        The number of frames, 1 ... 10000; default: the scenario's.
    only : sequence of str, optional
        A subset of ``"frames"``, ``"sheet"``, ``"cspace"`` to draw; default: all three.

    Returns
    -------
    None

    Raises
    ------
    InputError
        When ``path`` is not a directory or not a readable run, for a bad ``frames`` or an
        unknown or empty ``only``.
    KeyboardInterrupt
        On Ctrl-C while drawing; the directory is then left as it was.

    Examples
    --------
    >>> fg.run("scenarios/circle_roll.yaml").write("out/circle", frames=False)
    >>> fg.render("out/circle", size=(480, 360), only=["sheet"])
    """
    chosen = set(_FIGURES) if only is None else set(only)
    unknown = chosen - set(_FIGURES)
    if unknown:
        raise InputError(f"only: expected frames, sheet or cspace, got {sorted(unknown)[0]!r}")
    width, height = size
    _core.render(os.fspath(path), int(width), int(height),
                 None if frames is None else int(frames),
                 "frames" in chosen, "sheet" in chosen, "cspace" in chosen)


# ---- plans ----

class Plan:
    """A plan found for a task by :func:`plan`.

    Only a successful search makes a Plan (a task without a plan raises NoPlan), so it has
    no ``found`` flag: the former one, always True, is kept as a deprecated property.

    Attributes
    ----------
    scenario : Scenario
        The plan as a scenario, the type of ``Run.scenario`` (formerly the YAML text, now
        ``yaml``).
    yaml : str
        The plan as scenario YAML text, plan.yaml's (its comment header included), which
        ``fingergait run`` replays.
    stats : dict
        plan.json's dict: rotation, stages, rolls, gaits, slides, min_epsilon, ...

    Examples
    --------
    >>> p = fg.plan("scenarios/tasks/disk_three_fingers_90.yaml")
    >>> p.stats["stages"], [phase.kind for phase in p.scenario.phases]
    (3, ['roll', 'gait', 'gait', 'gait', 'roll'])
    >>> p.yaml.startswith("#")             # plan.yaml's text
    True
    >>> round(float(np.degrees(p.run().theta[-1])), 6)
    90.0
    """

    scenario: Scenario
    """The plan as a scenario (the type of ``Run.scenario``)."""
    yaml: str
    """The plan as scenario YAML text, plan.yaml's (its comment header included)."""
    stats: Dict[str, Any]
    """plan.json's dict: rotation, stages, rolls, gaits, slides, min_epsilon, ..."""

    def __init__(self, yaml: str, stats: Dict[str, Any], source: str) -> None:
        self.yaml = yaml
        self.stats = stats
        self.scenario = scenario_from_yaml(yaml, source)

    @property
    def found(self) -> bool:
        """Deprecated, always True: a Plan exists only for a task with a plan (a task
        without one raises NoPlan)."""
        warnings.warn("Plan.found is always True (a task without a plan raises NoPlan) and "
                      "is deprecated", DeprecationWarning, stacklevel=2)
        return True

    def run(self) -> Run:
        """Runs the plan, as ``fingergait plan`` does after the search.

        Returns
        -------
        Run
            The run of ``scenario``, the plan read back from its YAML text.

        Raises
        ------
        RunError
            When the run fails (with the partial run).
        KeyboardInterrupt
            On Ctrl-C, within a step.

        Examples
        --------
        >>> p = fg.plan("scenarios/tasks/disk_three_fingers_90.yaml")
        >>> p.run().failure is None
        True
        """
        return run(self.scenario)

    def __repr__(self) -> str:
        s = self.stats
        n = s.get("slides", 0)
        slides = f", {n} slide" + ("s" if n > 1 else "") if n else ""
        return f"Plan({s['stages']} stages, {s['rolls']} rolls, {s['gaits']} gaits{slides})"


def plan(task: Union[PathLike, Dict[str, Any]]) -> Plan:
    """Plans rolls, finger gaits (and slides) that reach a task's goal (``fingergait plan``).

    The GIL is released during the search.

    Parameters
    ----------
    task : str, os.PathLike or dict
        A task file's path, or a dict of the same keys (plan/task.h: a scenario
        without phases, with ``goal`` and ``planner``).

    Returns
    -------
    Plan
        The plan: its scenario, plan.yaml's text and plan.json's dict.

    Raises
    ------
    NoPlan
        When no plan reaches the goal (the CLI's exit 4), with the partial plan.
    InputError
        For a task that cannot be read or is not valid: a file's message names its line, a
        dict's the key path alone (``<task>: goal.rotation_deg: ...``).
    KeyboardInterrupt
        On Ctrl-C.

    Examples
    --------
    >>> p = fg.plan("scenarios/tasks/disk_three_fingers_90.yaml")
    >>> p.stats["gaits"] >= 2, type(p.scenario) is fg.Scenario
    (True, True)
    >>> import yaml
    >>> task = yaml.safe_load(open("scenarios/tasks/disk_three_fingers_90.yaml"))
    >>> task["mu"] = 0.05                  # the initial grasp does not hold
    >>> fg.plan(task)
    Traceback (most recent call last):
    ...
    fingergait.errors.NoPlan: ...
    >>> task["goal"]["rotation_deg"] = 3.14159  # radians by mistake
    >>> fg.plan(task)
    Traceback (most recent call last):
    ...
    fingergait.errors.InputError: <task>: goal.rotation_deg: rotation_deg is in degrees; ...
    """
    if isinstance(task, dict):
        source = "<task>"
        found, yaml, stats_json, blocked_by = _core.plan_text(json.dumps(task), source,
                                                              from_mapping=True)
    else:
        source = os.fspath(task)
        found, yaml, stats_json, blocked_by = _core.plan_file(source)
    stats = json.loads(stats_json)
    if not found:
        # The CLI's words: how far the furthest plan got, then what ended the search.
        reached = (f"reached {stats['rotation'] * 180 / math.pi:.6g}° of "
                   f"{stats['goal_rotation'] * 180 / math.pi:.6g}°")
        if any(stats["goal_translation"]):
            (x, y), (gx, gy) = stats["translation"], stats["goal_translation"]
            reached += f" and a translation of ({x:.6g}, {y:.6g}) of ({gx:.6g}, {gy:.6g})"
        reached += ": "
        raise NoPlan(reached + blocked_by, yaml, stats)
    return Plan(yaml, stats, os.path.join(os.path.dirname(source), "plan.yaml"))
