"""Runs of scenarios, as arrays, and what is made of a run directory: its MuJoCo export,
its page and its figures."""
from __future__ import annotations

import json
import os
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _fingergait as _core
from ._common import PathLike, _renamed_keywords
from ._scenario import Scenario, load_scenario
from .errors import InputError, RunError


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
