"""Sweeps of plans, runs or force-closure tests over a grid of task edits, on Dask (the
implementation of fg.sweep and of the command, fingergait/sweep.py). By concern: the sweep
file, read as the C++ reads a task, its axes' paths and its points (spec), one point on a
worker, its task read by the C++ loader (point), the points out and results in
(schedule), the embedded cluster (cluster), the output directory (store), its tables
(results), sweep.png (figure), Ctrl-C (interrupt), the sweep's loop (runner) and the
command line (command).

``python3 -m fingergait.sweep SWEEP.yaml --out DIR [--scheduler ADDRESS] [--workers N]
[--resume]`` (``fingergait sweep`` hands its arguments here) and :func:`sweep` in Python.

A sweep file::

    task: ../tasks/ellipse_rotate_120.yaml   # a path relative to this file, or the task inline
    what: plan                               # plan | run | fc
    axes:
      - {path: mu, values: [0.2, 0.3, 0.4]}
      - {path: goal.rotation_deg, range: {from: 90, to: 180, count: 4}}
      - {path: object.b, random: {low: 1.5, high: 3, count: 5}}
    mode: grid                               # grid (the product, first axis slowest) | zip
    seed: 1                                  # for random axes

``scenario:`` instead of ``task:`` sweeps a scenario (``what: run`` or ``fc``). A path is dotted
into the task: ``mu``, ``goal.rotation_deg``, ``planner.mu_margin``,
``hand.fingers[2].links[1]``, ``hand.fingers[*].base`` (every finger), ``object`` (the SPEC
string) or one of its parameters, ``object.a``, ``object.b``, ``object.p``, ``object.r``; a
path to a key that the task's format has not (the C++ loader says so of the axis's first
value), or two axes on one path, is refused for the whole file.

Every point is the task with its axis values written in, so any point replays alone from
DIR/points/ID/ (its task.yaml). DIR/results.csv has one row per point in point order whatever
the scheduling; every number in shortest round-trip form, so that, less wall_s and worker, the
file is the same with one worker, many, or a cluster. Points are Dask tasks of plain data (the
point's task text in, its row and files' bytes out), keyed by point id (pure=False); points
shorter than 50 ms go in batches of consecutive points, one task each, every point in it
reported as alone (:class:`schedule.Batcher`). The command's embedded cluster forks its
workers from itself (:func:`cluster.cluster_settings`). The client writes each point's
directory whole as it completes (renamed into place), so a killed worker costs only its
points, --resume skips those already on disk, and Ctrl-C (:class:`interrupt.Interrupt`)
leaves every finished point there and
nothing half-written (exit 130).
"""
from .command import main
from .results import COLUMNS_AFTER_AXES, OUTCOMES, frame
from .runner import sweep
from .spec import SweepError, load_spec

__all__ = ["COLUMNS_AFTER_AXES", "OUTCOMES", "SweepError", "frame", "load_spec", "main", "sweep"]
