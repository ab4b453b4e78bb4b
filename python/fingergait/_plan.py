"""Plans: the search for rolls, finger gaits and slides that reach a task's goal."""
from __future__ import annotations

import json
import math
import os
import warnings
from typing import Any, Dict, Union

from . import _fingergait as _core
from ._common import PathLike
from ._run import Run, run
from ._scenario import Scenario, scenario_from_yaml
from .errors import NoPlan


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
