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
    """Bad input: a malformed SPEC or scenario, a number out of range, a file that cannot
    be read or written. The message is the line `fingergait` prints (without its
    "fingergait: " prefix), e.g. "s.yaml line 12: phases[2].roll.duration: must be > 0, got 0".
    """


class EnvironmentFailure(OSError):
    """The environment, not the input: no OpenGL context (neither OSMesa nor EGL opens or
    makes one current), or an output file that the medium cannot take (disk full, a file
    size limit, an I/O error). The CLI's exit 5; the message is what it prints after
    "fingergait: environment: ". Named so as not to shadow the builtin EnvironmentError
    (an alias of OSError, which this subclasses)."""


class RunError(RuntimeError):
    """A run that stopped early (the CLI's exit 3): ``kind`` (summary.json's failure.kind:
    "solver", "singular_contact", "kinematic_singularity", "unreachable", "interference",
    "force_closure" or "joint_limit"), the time ``t``, the ``phase`` (0-based), the
    ``cause``, and the partial ``run``, a Run up to the instant of the failure."""

    def __init__(self, message: str, kind: str, t: float, phase: int, cause: str,
                 run: "Run") -> None:
        super().__init__(message)
        self.kind = kind
        self.t = t
        self.phase = phase
        self.cause = cause
        self.run = run


class NoPlan(RuntimeError):
    """No plan reached the task's goal within the planner's budget (the CLI's exit 4). The
    message is what blocked the furthest partial plan; ``partial`` is that partial plan as
    scenario YAML text (partial.yaml) and ``stats`` plan.json's dict."""

    def __init__(self, message: str, partial: str, stats: "dict[str, Any]") -> None:
        super().__init__(message)
        self.partial = partial
        self.stats = stats
        self.blocked_by: Optional[str] = stats.get("blocked_by")
