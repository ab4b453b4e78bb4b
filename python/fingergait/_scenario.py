"""Scenarios and their phases, read-only views of what the scenario reader parsed."""
from __future__ import annotations

import dataclasses
import os
from typing import Any, Dict, Optional, Tuple, Union

from . import _fingergait as _core
from ._common import PathLike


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
