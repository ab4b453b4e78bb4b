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

from typing import Any, List, NamedTuple, Optional, Sequence, Tuple, Union

import numpy as np

from . import _fingergait as _core
from ._batch import (FcBatchResult, ObjectLike, Shape, _object, fc_batch, mu_critical,
                     mu_critical_batch)
from ._common import PathLike, _renamed_keywords
from ._plan import Plan, plan
from ._run import Run, export_mujoco, render, run, view
# (ObjectLike, PathLike, Phase, Point and Joints: the type aliases the stubs name.)
from ._scenario import (GaitPhase, Joints, Phase, Point, RollPhase, Scenario, SlidePhase,
                        load_scenario, scenario_from_yaml)
from .errors import EnvironmentFailure, InputError, NoPlan, RunError

__all__ = [
    "EnvironmentFailure", "FcResult", "GaitPhase", "InputError", "NoPlan", "Plan", "RollPhase",
    "Run", "RunError",
    "Scenario", "SlidePhase", "atlas", "export_mujoco", "fc", "fc_wrenches", "load_scenario",
    "plan", "render", "run", "scenario_from_yaml", "sweep", "view",
    # batch queries from numpy (_batch.py); scenarios (_scenario.py), runs (_run.py) and
    # plans (_plan.py) are defined in modules of their own
    "FcBatchResult", "Shape", "fc_batch", "mu_critical", "mu_critical_batch",
]
__version__ = "0.1.0"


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
