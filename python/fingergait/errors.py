"""The exceptions of fingergait.

InputError is bad input, with the one-line message the command-line program prints for it;
RunError is a run that failed (the partial run attached); NoPlan is a task without a plan;
EnvironmentFailure is the machine failing the call (no OpenGL context, a disk that is full).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Optional

if TYPE_CHECKING:  # pragma: no cover
    from . import Run


class InputError(ValueError):
    """Bad input (the CLI's exit 2).

    A malformed SPEC or scenario, a number out of range, a file that cannot be read or
    written. The message is the line ``fingergait`` prints (without its "fingergait: "
    prefix), e.g. "s.yaml line 12: phases[2].roll.duration: must be > 0, got 0"; a dict
    given for a file is placed by key path alone, "<task>: goal.rotation_deg: ..."; a
    keyword argument is named where the CLI names its flag.

    Parameters
    ----------
    message : str
        The one-line message.

    Examples
    --------
    >>> try:
    ...     fg.fc("ellipse:4", mu=0.3, contacts=[0, 1])
    ... except fg.InputError as e:
    ...     print(e)
    object 'ellipse:4': ellipse needs two numbers A,B
    """


class EnvironmentFailure(OSError):
    """The environment, not the input: no OpenGL context (neither OSMesa nor EGL opens or
    makes one current), or an output file that the medium cannot take (disk full, a file
    size limit, an I/O error). The CLI's exit 5; the message is what it prints after
    "fingergait: environment: ". Named so as not to shadow the builtin EnvironmentError
    (an alias of OSError, which this subclasses).

    Parameters
    ----------
    message : str
        What failed and why, e.g. "GlContext: no backend: OSMesa: ...; EGL: ...".

    Examples
    --------
    >>> issubclass(fg.EnvironmentFailure, OSError)
    True
    """


class RunError(RuntimeError):
    """A run that stopped early (the CLI's exit 3), raised by :func:`fingergait.run`.

    Parameters
    ----------
    message : str
        The CLI's one-line message.
    kind : str
        summary.json's failure.kind: "solver", "singular_contact", "kinematic_singularity",
        "unreachable", "interference", "force_closure" or "joint_limit".
    t : float
        The time of the failure.
    phase : int
        The phase it failed in (0-based).
    cause : str
        What stopped it.
    run : Run
        The partial run, up to the instant of the failure (its ``failure`` is set).

    Attributes
    ----------
    kind, t, phase, cause, run
        As the parameters.

    Examples
    --------
    >>> text = open("scenarios/circle_roll.yaml").read() + "integrator: {max_steps: 5}\\n"
    >>> try:
    ...     fg.run(fg.scenario_from_yaml(text, "fails.yaml"))
    ... except fg.RunError as e:
    ...     print(e.kind, e.phase, len(e.run))
    solver 0 6
    """

    def __init__(self, message: str, kind: str, t: float, phase: int, cause: str,
                 run: "Run") -> None:
        super().__init__(message)
        self.kind = kind
        self.t = t
        self.phase = phase
        self.cause = cause
        self.run = run


class NoPlan(RuntimeError):
    """No plan reached the task's goal within the planner's budget (the CLI's exit 4).

    Raised by :func:`fingergait.plan`.

    Parameters
    ----------
    message : str
        "reached X° of Y°: " and what ended the search (plan.json's ``blocked_by``), as the
        CLI's line says it.
    partial : str
        That partial plan as scenario YAML text (partial.yaml).
    stats : dict
        plan.json's dict (its ``found`` False).

    Attributes
    ----------
    partial : str
        As the parameter.
    stats : dict
        As the parameter.
    blocked_by : str or None
        ``stats["blocked_by"]``.

    Examples
    --------
    >>> import yaml
    >>> task = yaml.safe_load(open("scenarios/tasks/disk_three_fingers_90.yaml"))
    >>> task["mu"] = 0.05
    >>> try:
    ...     fg.plan(task)
    ... except fg.NoPlan as e:
    ...     print(e.stats["found"], "phases:" in e.partial)
    False True
    """

    def __init__(self, message: str, partial: str, stats: "dict[str, Any]") -> None:
        super().__init__(message)
        self.partial = partial
        self.stats = stats
        self.blocked_by: Optional[str] = stats.get("blocked_by")
