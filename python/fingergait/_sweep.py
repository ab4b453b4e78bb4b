"""Sweeps of plans, runs or force-closure tests over a grid of task edits, on Dask (the
implementation of fg.sweep and of the command, fingergait/sweep.py).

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
string) or one of its parameters, ``object.a``, ``object.b``, ``object.p``, ``object.r``.

Every point is the task with its axis values written in, so any point replays alone from
DIR/points/ID/ (its task.yaml). DIR/results.csv has one row per point in point order whatever
the scheduling; every number in shortest round-trip form, so that, less wall_s and worker, the
file is the same with one worker, many, or a cluster. Points are Dask tasks of plain data (the
point's task text in, its row and files' bytes out), keyed by point id (pure=False); points
shorter than 50 ms go in batches of consecutive points, one task each, every point in it
reported as alone (:class:`_Batcher`). The command's embedded cluster forks its workers
from itself (:func:`_cluster_settings`). The client writes each point's directory whole as it
completes (renamed into place), so a killed worker costs only its points, --resume skips
those already on disk, and Ctrl-C (:class:`_Interrupt`) leaves every finished point there and
nothing half-written (exit 130).
"""
from __future__ import annotations

import argparse
import collections
import contextlib
import copy
import itertools
import json
import logging
import math
import os
import re
import shutil
import signal
import socket
import sys
import tempfile
import threading
import time
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np
import yaml

# libyaml's loader and dumper where PyYAML has them (a point's task text is parsed on the
# worker and written by the client, a few times faster than in Python; the two write the
# same text for a task).
_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_Dumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)

OUTCOMES = ("planned", "no_plan", "run_failed", "input_error", "internal_error")
COLUMNS_AFTER_AXES = ("outcome", "stages", "rolls", "gaits", "slides", "min_epsilon", "mu_margin",
                      "rotation_deg", "message", "simulated_rows", "wall_s", "worker")
# The object SPEC's parameters by name, in the SPEC's order (core/curve.h).
SHAPE_PARAMETERS = {"ellipse": ("a", "b"), "circle": ("r",), "superellipse": ("a", "b", "p")}


class SweepError(ValueError):
    """A sweep file that is wrong as a whole (exit 2): one line naming the file and field."""


# ---- the spec -------------------------------------------------------------------------------

def _fail(source: str, field: str, what: str) -> SweepError:
    return SweepError(f"{source}: {field}: {what}")


def _short(x: float) -> float:
    """A range's value as the nearest short decimal: rounded to 15 significant digits, so
    that from 0.2 to 1.0 in 17 steps gives 0.3, not 0.30000000000000004 (a double holds 15
    digits exactly, so a value written in the sweep file with 15 or fewer is kept as it is)."""
    return float(f"{float(x):.15g}")


def _axis_values(source: str, k: int, axis: Any, seed: int) -> List[Any]:
    where = f"axes[{k}]"
    if not isinstance(axis, dict) or "path" not in axis:
        raise _fail(source, where, "must be a map with a path and values, range or random")
    kinds = [key for key in ("values", "range", "random") if key in axis]
    unknown = sorted(set(axis) - {"path", "values", "range", "random"})
    if unknown:
        raise _fail(source, f"{where}.{unknown[0]}", "unknown key (expected path and one of "
                    "values, range, random)")
    if len(kinds) != 1:
        raise _fail(source, where, "needs exactly one of values, range, random")
    kind = kinds[0]
    if kind == "values":
        values = axis["values"]
        if not isinstance(values, list) or not values:
            raise _fail(source, f"{where}.values", "must be a non-empty list")
        return values
    spec = axis[kind]
    if not isinstance(spec, dict):
        raise _fail(source, f"{where}.{kind}", "must be a map")
    keys = ("from", "to", "count") if kind == "range" else ("low", "high", "count")
    for key in keys:
        if key not in spec:
            raise _fail(source, f"{where}.{kind}.{key}", "missing (required)")
    count = spec["count"]
    if not isinstance(count, int) or isinstance(count, bool) or count < 1:
        raise _fail(source, f"{where}.{kind}.count", f"must be a whole number ≥ 1, got {count!r}")
    a, b = spec[keys[0]], spec[keys[1]]
    for key, v in ((keys[0], a), (keys[1], b)):
        if not isinstance(v, (int, float)) or isinstance(v, bool) or not math.isfinite(v):
            raise _fail(source, f"{where}.{kind}.{key}", f"must be a finite number, got {v!r}")
    if kind == "range":
        if count == 1:
            return [_short(float(a))]
        return [_short(a + (b - a) * i / (count - 1)) for i in range(count)]
    rng = np.random.default_rng([seed, k])  # one stream per axis: adding an axis moves no other
    return [float(v) for v in rng.uniform(a, b, count)]


MAX_FILE_BYTES = 16 << 20  # as the scenario reader's limit


def _read_yaml(path: str, name: str) -> Any:
    """The YAML document of a file, or SweepError saying, after name, why not."""
    try:
        with open(path, "rb") as f:
            data = f.read(MAX_FILE_BYTES + 1)
    except OSError as e:
        raise SweepError(f"{name}: cannot be read ({e.strerror})") from None
    if len(data) > MAX_FILE_BYTES:
        raise SweepError(f"{name}: the file is larger than 16 MiB")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise SweepError(f"{name}: not UTF-8 text (byte {e.start + 1})") from None
    try:
        return yaml.load(text, Loader=_Loader)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f" line {mark.line + 1}" if mark is not None else ""
        what = getattr(e, "problem", None) or str(e).splitlines()[0]
        raise SweepError(f"{name}{where}: YAML syntax error ({what})") from None


def load_spec(spec_or_path: Any) -> Dict[str, Any]:
    """The sweep spec, read and checked: the task (a dict), what, the axes and their points."""
    if isinstance(spec_or_path, dict):
        spec, source, base = copy.deepcopy(spec_or_path), "<sweep>", os.getcwd()
    else:
        source = os.fspath(spec_or_path)
        base = os.path.dirname(os.path.abspath(source))
        spec = _read_yaml(source, source)
    if not isinstance(spec, dict):
        raise _fail(source, "(document)", "must be a map")
    unknown = sorted(set(spec) - {"task", "scenario", "what", "axes", "mode", "seed"})
    if unknown:
        raise _fail(source, unknown[0], "unknown key (expected task or scenario, what, axes, "
                    "mode, seed)")
    if ("task" in spec) == ("scenario" in spec):
        raise _fail(source, "task", "give exactly one of task and scenario")
    which = "task" if "task" in spec else "scenario"
    task = spec[which]
    if isinstance(task, str):
        path = task if os.path.isabs(task) else os.path.join(base, task)
        task = _read_yaml(path, f"{source}: {which}: {task}")
        task_base = os.path.dirname(os.path.abspath(path))
    else:
        task_base = base
    if not isinstance(task, dict):
        raise _fail(source, which, "must be a path or a map")
    # A points file named by the task is found from the task's folder, wherever points run.
    obj = task.get("object")
    if isinstance(obj, str) and obj.startswith("points:") and not os.path.isabs(obj[7:]):
        task["object"] = "points:" + os.path.join(task_base, obj[7:])
    what = spec.get("what", "plan" if which == "task" else "run")
    if what not in ("plan", "run", "fc"):
        raise _fail(source, "what", f"must be plan, run or fc, got {what!r}")
    if what == "plan" and which != "task":
        raise _fail(source, "what", "plan needs a task (with a goal), not a scenario")
    seed = spec.get("seed", 1)
    if not isinstance(seed, int) or isinstance(seed, bool) or seed < 0:
        raise _fail(source, "seed", f"must be a whole number ≥ 0, got {seed!r}")
    axes = spec.get("axes")
    if not isinstance(axes, list) or not axes:
        raise _fail(source, "axes", "must be a non-empty list")
    paths = []
    values = []
    for k, axis in enumerate(axes):
        vals = _axis_values(source, k, axis, seed)
        path = axis["path"]
        if not isinstance(path, str) or not path:
            raise _fail(source, f"axes[{k}].path", "must be a dotted path into the task")
        try:
            _apply(copy.deepcopy(task), path, vals[0])
        except KeyError as e:
            raise _fail(source, f"axes[{k}].path", f"{path}: {e.args[0]}") from None
        paths.append(path)
        values.append(vals)
    mode = spec.get("mode", "grid")
    if mode == "grid":
        points = list(itertools.product(*values))
    elif mode == "zip":
        if len({len(v) for v in values}) != 1:
            raise _fail(source, "mode", "zip needs axes of one length, got " +
                        ", ".join(str(len(v)) for v in values))
        points = list(zip(*values))
    else:
        raise _fail(source, "mode", f"must be grid or zip, got {mode!r}")
    if not points:
        raise _fail(source, "axes", "the grid is empty")
    return {"source": source, "which": which, "task": task, "what": what, "paths": paths,
            "points": [list(p) for p in points], "mode": mode, "seed": seed,
            "spec": spec}


_STEP = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)((?:\[(?:\d+|\*)\])*)$")


def _apply(task: Dict[str, Any], path: str, value: Any) -> None:
    """Writes value at the dotted path into task (KeyError with a reason for a bad path)."""
    parts = path.split(".")
    if parts[0] == "object" and len(parts) == 2:  # a parameter of the SPEC string
        spec = task.get("object")
        if not isinstance(spec, str) or ":" not in spec:
            raise KeyError("the task has no object SPEC")
        kind, args = spec.split(":", 1)
        names = SHAPE_PARAMETERS.get(kind)
        if names is None or parts[1] not in names:
            raise KeyError(f"{kind} has no parameter {parts[1]!r}" +
                           (f" (it has {', '.join(names)})" if names else ""))
        numbers = args.split(",")
        numbers[names.index(parts[1])] = repr(float(value))
        task["object"] = kind + ":" + ",".join(numbers)
        return
    targets: List[Tuple[Any, Any]] = [(None, task)]
    for n, part in enumerate(parts):
        m = _STEP.match(part)
        if not m:
            raise KeyError(f"{part!r} is not a key or key[index]")
        key, indices = m.group(1), re.findall(r"\[(\d+|\*)\]", m.group(2))
        steps: List[Any] = [key] + [int(i) if i != "*" else "*" for i in indices]
        for s_i, step in enumerate(steps):
            last = n == len(parts) - 1 and s_i == len(steps) - 1
            nxt: List[Tuple[Any, Any]] = []
            for _, node in targets:
                if step == "*":
                    if not isinstance(node, list):
                        raise KeyError("[*] of something that is not a list")
                    keys = list(range(len(node)))
                elif isinstance(step, int):
                    if not isinstance(node, list) or step >= len(node):
                        raise KeyError(f"no [{step}] there")
                    keys = [step]
                else:
                    if not isinstance(node, dict):
                        raise KeyError(f"{step!r} of something that is not a map")
                    if step not in node and not last:
                        node[step] = {}
                    keys = [step]
                for k in keys:
                    if last:
                        node[k] = copy.deepcopy(value)
                    else:
                        nxt.append((node, node[k]))
            targets = nxt


def point_task(spec: Dict[str, Any], k: int) -> Dict[str, Any]:
    """The task of point k: the sweep's task with the point's axis values written in."""
    task = copy.deepcopy(spec["task"])
    for path, value in zip(spec["paths"], spec["points"][k]):
        _apply(task, path, value)
    return task


# ---- one point, on a worker ---------------------------------------------------------------

def _num(x: Any) -> str:
    """A number in shortest round-trip form; '' for none."""
    if x is None:
        return ""
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, int):
        return str(x)
    if isinstance(x, float):
        return repr(x) if math.isfinite(x) else ("inf" if x > 0 else "-inf" if x < 0 else "nan")
    return str(x)


def run_point(payload: Dict[str, Any]) -> Dict[str, Any]:
    """Plans, runs or tests one point (plain data in: its task as YAML text; out: its row and
    its files' bytes). Runs on a Dask worker or in-process."""
    import fingergait as fg  # on the worker

    t0 = time.perf_counter()
    task = yaml.load(payload["task_yaml"], Loader=_Loader)
    row: Dict[str, Any] = {"outcome": "", "message": ""}
    files: Dict[str, str] = {"task.yaml": payload["task_yaml"]}
    what = payload["what"]
    try:
        if what == "plan":
            try:
                p = fg.plan(task)
                s = p.stats
                row["outcome"] = "planned"
                files["plan.yaml"] = p.yaml
            except fg.NoPlan as e:
                s = e.stats
                row["outcome"] = "no_plan"
                row["message"] = e.blocked_by or str(e)
                files["partial.yaml"] = e.partial
            for key in ("stages", "rolls", "gaits", "slides", "min_epsilon", "mu_margin",
                        "simulated_rows"):
                row[key] = s.get(key)
            row["rotation_deg"] = s["rotation"] * 180.0 / math.pi
            stats = {k: v for k, v in s.items() if k != "wall_s"}
            files["plan.json"] = json.dumps(stats, indent=2, sort_keys=True) + "\n"
        elif what == "run":
            # The text is the point's dict written out: messages name key paths, as the
            # axes do, not its lines.
            sc = fg.Scenario(fg._core.scenario_from_yaml(payload["task_yaml"], "<point>",
                                                         from_mapping=True))
            try:
                r = fg.run(sc)
                row["outcome"] = "planned"
            except fg.RunError as e:
                r = e.run
                row["outcome"] = "run_failed"
                row["message"] = str(e)
            row["rotation_deg"] = float(r.summary["final_theta"]) * 180.0 / math.pi
            row["simulated_rows"] = len(r)
            files["trajectory.csv"] = r.trajectory_csv()
        else:  # fc: the initial contacts
            u = [f["contact"]["u"] for f in task["initial"]["fingers"] if "contact" in f]
            res = fg.fc(task["object"], float(task["mu"]), u)
            row["outcome"] = "planned" if res.force_closure else "no_plan"
            row["min_epsilon"] = float(res.epsilon)
            row["message"] = "" if res.force_closure else "not force-closure"
    except fg.InputError as e:
        row["outcome"] = "input_error"
        row["message"] = str(e).splitlines()[0] if str(e) else "input error"
    except Exception as e:  # a bug: its line, and the sweep goes on
        row["outcome"] = "internal_error"
        row["message"] = f"{type(e).__name__}: {e}".splitlines()[0]
    row["wall_s"] = time.perf_counter() - t0
    row["worker"] = f"{socket.gethostname()}:{os.getpid()}"
    return {"point": payload["point"], "row": row, "files": files}


# ---- the client: points out, results in, files on disk -------------------------------------

def _point_dir(out: str, k: int) -> str:
    return os.path.join(out, "points", f"{k:05d}")


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _write_atomic(path: str, text: str) -> None:
    d = os.path.dirname(path)
    os.makedirs(d, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".tmp-", dir=d)
    try:
        os.fchmod(fd, 0o666 & ~_umask())  # as open() would make it, not mkstemp's 0600
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


_TMP = ".tmp-"  # in the name of whatever is being written; none is left once a write ends


def _store(out: str, result: Dict[str, Any]) -> None:
    """A point's directory, whole or not at all: its files and result.json (the mark of a
    point on disk) written into a hidden directory beside it, which is then renamed."""
    final = _point_dir(out, result["point"])
    points = os.path.dirname(final)
    os.makedirs(points, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix="." + os.path.basename(final) + _TMP, dir=points)
    try:
        os.chmod(tmp, 0o777 & ~_umask())  # as os.mkdir would make it, not mkdtemp's 0700
        for name, text in result["files"].items():
            with open(os.path.join(tmp, name), "w", encoding="utf-8") as f:
                f.write(text)
        with open(os.path.join(tmp, "result.json"), "w", encoding="utf-8") as f:
            f.write(json.dumps({"point": result["point"], "row": result["row"]}, sort_keys=True))
        if os.path.isdir(final):  # the point run again (no --resume): the new one replaces it
            shutil.rmtree(final)
        os.rename(tmp, final)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def _clean(out: str) -> None:
    """What a sweep killed outright (SIGKILL, power) may have left half-written: hidden
    temporary files and point directories, never a finished point."""
    for d in (out, os.path.join(out, "points")):
        with contextlib.suppress(OSError):
            for name in os.listdir(d):
                if name.startswith(".") and _TMP in name:
                    path = os.path.join(d, name)
                    if os.path.isdir(path):
                        shutil.rmtree(path, ignore_errors=True)
                    else:
                        with contextlib.suppress(OSError):
                            os.unlink(path)


def _stored(out: str, k: int, task_yaml: str) -> Optional[Dict[str, Any]]:
    """Point k's result on disk, if it is there and is of this point's task (a directory of
    another sweep's points is run again, not reused)."""
    d = _point_dir(out, k)
    try:
        with open(os.path.join(d, "task.yaml"), encoding="utf-8") as f:
            if f.read() != task_yaml:
                return None
        with open(os.path.join(d, "result.json"), encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def results_csv(spec: Dict[str, Any], rows: Sequence[Dict[str, Any]]) -> str:
    """results.csv's text: the point, one column per axis, then COLUMNS_AFTER_AXES."""
    def cell(v: Any) -> str:
        text = _num(v) if not isinstance(v, str) else v
        if isinstance(v, (list, dict)):
            text = json.dumps(v)
        if any(c in text for c in ',"\n'):
            text = '"' + text.replace('"', '""').replace("\n", " ") + '"'
        return text

    lines = [",".join(["point"] + [cell(p) for p in spec["paths"]] + list(COLUMNS_AFTER_AXES))]
    for k, row in enumerate(rows):
        vals = [str(k)] + [cell(v) for v in spec["points"][k]]
        vals += [cell(row.get(c)) for c in COLUMNS_AFTER_AXES]
        lines.append(",".join(vals))
    return "\n".join(lines) + "\n"


def _payloads(spec: Dict[str, Any]) -> List[Dict[str, Any]]:
    return [{"point": k, "what": spec["what"],
             "task_yaml": yaml.dump(point_task(spec, k), Dumper=_Dumper, sort_keys=False)}
            for k in range(len(spec["points"]))]


def run_batch(payloads: List[Dict[str, Any]]) -> List[Dict[str, Any]]:
    """Several short points as one Dask task: each point's result as :func:`run_point`
    gives it alone (its own wall_s and worker), so a batch changes no byte of any row or
    file."""
    return [run_point(p) for p in payloads]


# Points shorter than BATCH_BELOW_S are sent in batches of about BATCH_S each: a Dask task
# costs the scheduler and the client about a millisecond whatever it does.
BATCH_BELOW_S = 0.05
BATCH_S = 0.2
FC_GUESS_S = 0.001  # an fc point: its task parsed and one fg.fc
# The finished points whose median is the estimate: one point is no estimate (a plan sweep's
# first to finish is often one without a plan, found in a few ms, among points of 0.1-0.5 s).
ESTIMATE_FROM = 3


class _Batcher:
    """The points still to send, cut into tasks as they are sent. Until ESTIMATE_FROM points
    of the sweep have finished, a point of a plan or run sweep is sent alone and an fc point
    is taken to last FC_GUESS_S; then the median of the finished points' wall_s decides. A
    batch is consecutive points lasting from BATCH_BELOW_S to BATCH_S: the longest while a
    quarter of what is left per worker is longer, so that at the end every worker still has
    work."""

    def __init__(self, todo: Sequence[Dict[str, Any]], what: str, batch: bool) -> None:
        self.queue = collections.deque(todo)
        self.batch = batch
        self.estimate: Optional[float] = FC_GUESS_S if what == "fc" else None
        self.durations: List[float] = []

    def finished(self, wall_s: float) -> None:
        self.durations.append(wall_s)
        if len(self.durations) < ESTIMATE_FROM:
            return
        if len(self.durations) <= 64 or len(self.durations) % 16 == 0:
            self.estimate = float(np.median(self.durations[-256:]))

    def take(self, workers: int) -> List[Dict[str, Any]]:
        size = 1
        if self.batch and self.estimate is not None and self.estimate < BATCH_BELOW_S:
            shortest = int(BATCH_BELOW_S / max(self.estimate, 1e-6))
            longest = max(shortest, int(BATCH_S / max(self.estimate, 1e-6)))
            size = min(longest, max(shortest, math.ceil(len(self.queue) / (4 * max(workers, 1)))))
        return [self.queue.popleft() for _ in range(max(1, min(size, len(self.queue))))]


def _task_key(batch: Sequence[Dict[str, Any]]) -> str:
    """A task's key, from its point ids: fingergait-point-ID, or fingergait-points-FIRST-LAST
    for a batch (consecutive points of those still to run)."""
    first, last = batch[0]["point"], batch[-1]["point"]
    return f"fingergait-point-{first}" if len(batch) == 1 else f"fingergait-points-{first}-{last}"


class _Interrupt:
    """Ctrl-C (SIGINT) while the sweep runs in the main thread: a KeyboardInterrupt, except
    inside `with self.deferred():` (a point being written, the final files), where it waits
    for the block's end; so an interrupted sweep never leaves half a point.

    Python drops an exception raised in a destructor, printing it: a KeyboardInterrupt that
    falls in one (a Dask future's, released as the loop moves on) would be lost, the sweep
    running on to its end. While the sweep runs, such a one is not printed and the signal
    is sent again a moment later (:meth:`_unraisable`)."""

    def __init__(self) -> None:
        self.depth = 0
        self.pending = False
        self.active = False
        self.previous: Any = None
        self.previous_hook: Any = None
        self.installed = (threading.current_thread() is threading.main_thread() and
                          signal.getsignal(signal.SIGINT) is signal.default_int_handler)

    def _handler(self, signum: int, frame: Any) -> None:
        if self.depth:
            self.pending = True
        else:
            raise KeyboardInterrupt

    def _unraisable(self, unraisable: Any) -> None:
        if (self.active and unraisable.exc_type is not None and
                issubclass(unraisable.exc_type, KeyboardInterrupt)):
            threading.Timer(0.005, self._again).start()  # out of the destructor by then
        else:
            self.previous_hook(unraisable)

    def _again(self) -> None:
        if self.active:
            signal.pthread_kill(threading.main_thread().ident, signal.SIGINT)

    def __enter__(self) -> "_Interrupt":
        if self.installed:
            self.previous = signal.signal(signal.SIGINT, self._handler)
            self.previous_hook, sys.unraisablehook = sys.unraisablehook, self._unraisable
            self.active = True
        return self

    def __exit__(self, *exc: Any) -> None:
        if self.installed:
            self.active = False
            sys.unraisablehook = self.previous_hook
            signal.signal(signal.SIGINT, self.previous)

    @contextlib.contextmanager
    def deferred(self):
        self.depth += 1
        try:
            yield
        finally:
            self.depth -= 1
        if not self.depth and self.pending:
            self.pending = False
            raise KeyboardInterrupt


@contextlib.contextmanager
def _sigint_ignored():
    """SIGINT ignored while the embedded cluster starts its worker processes, which inherit
    it: Ctrl-C at a terminal reaches the whole process group, and the client, not each
    worker, is to stop the sweep (it then closes the cluster)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


def _stop_resource_tracker() -> None:
    """Ends multiprocessing's resource tracker, which the embedded cluster's worker processes
    started, and waits for it: else it outlives the sweep's process for a moment, the last
    process of the sweep's still running when the command has ended."""
    try:
        from multiprocessing import resource_tracker
        stop = getattr(resource_tracker._resource_tracker, "_stop", None)
        if stop is not None:
            stop()
    except Exception:  # a private interface of multiprocessing: where it differs, it exits alone
        pass


def _progress(total: int, done: int):
    try:
        from tqdm import tqdm
        return tqdm(total=total, initial=done, unit="point", file=sys.stderr, dynamic_ncols=True,
                    disable=None, desc="sweep")
    except ImportError:  # tqdm is optional
        return None


def _sweep_json(spec: Dict[str, Any], rows: Sequence[Dict[str, Any]], wall: float, workers: int,
                address: str, timing: Dict[str, float]) -> str:
    """sweep.json: the spec, the counts by outcome, the wall time (with, apart, the start-up
    before the first point was sent and the points' own span), workers and scheduler."""
    counts = {o: sum(r.get("outcome") == o for r in rows) for o in OUTCOMES}
    info = {"spec": spec["spec"], "points": len(rows), "counts": counts, "wall_s": wall,
            "workers": workers, "scheduler": address}
    if "points_start" in timing and "points_end" in timing:
        info["points_wall_s"] = timing["points_end"] - timing["points_start"]
        info["start_s"] = timing["points_start"] - timing["t0"]
    return json.dumps(info, indent=2, sort_keys=True, default=str) + "\n"


def _figure_spec(spec: Dict[str, Any]) -> Optional[Dict[str, Any]]:
    """The spec of sweep.png, its axes those that vary (an axis of one value is a setting,
    not a dimension); None where there is no figure to draw: none or more than two vary, or
    a value is not a number."""
    numeric = all(isinstance(v, (int, float)) and not isinstance(v, bool)
                  for p in spec["points"] for v in p)
    varying = [k for k in range(len(spec["paths"])) if len({p[k] for p in spec["points"]}) > 1]
    if not numeric or not 1 <= len(varying) <= 2:
        return None
    return dict(spec, paths=[spec["paths"][k] for k in varying],
                points=[[p[k] for k in varying] for p in spec["points"]])


def _figure_modules() -> Optional[Tuple[Any, Any]]:
    """matplotlib's Figure and its Agg canvas, or None without matplotlib. Not pyplot: it
    would set the backend of the whole process (a user's too) and keep figures alive."""
    try:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
    except ImportError:
        return None
    return Figure, FigureCanvasAgg


class _FigurePrefetch:
    """matplotlib imported on a thread of its own while the points run (about half a second
    of the client's, which the figure would otherwise add after them), started once a core
    of this machine has no point to run: from the start with one worker on two cores, in
    the sweep's tail with as many workers as cores."""

    def __init__(self, wanted: bool) -> None:
        self.wanted = wanted
        self.thread: Optional[threading.Thread] = None

    def running(self, points: int) -> None:
        """Told how many points are running; starts the import if a core is left free."""
        if self.wanted and self.thread is None and points < (os.cpu_count() or 1):
            # Not a daemon: an interrupted sweep's exit waits for the import to end rather
            # than tearing down the interpreter under it.
            self.thread = threading.Thread(target=_figure_modules, name="fingergait-figure")
            self.thread.start()

    def join(self) -> None:
        if self.thread is not None:
            self.thread.join()


def _figure(spec: Dict[str, Any], rows: Sequence[Dict[str, Any]], path: str) -> None:
    """sweep.png: for one axis, stages and ε against it; for two, a map of outcome and ε."""
    shown = _figure_spec(spec)
    modules = _figure_modules() if shown is not None else None
    if shown is None or modules is None:
        return
    figure, canvas = modules
    fig = figure(figsize=(6.4, 4.0 if len(shown["paths"]) == 1 else 4.9), dpi=100)
    canvas(fig)
    ax = fig.subplots()
    if len(shown["paths"]) == 1:
        _plot_one_axis(ax, shown, rows)
    else:
        _plot_two_axes(fig, ax, shown, rows)
    ax.set_title(f"{os.path.basename(shown['source'])}: {shown['what']} over {len(rows)} points")
    fig.tight_layout()
    fd, tmp = tempfile.mkstemp(prefix=".sweep.png.tmp-", dir=os.path.dirname(path))
    os.fchmod(fd, 0o666 & ~_umask())
    os.close(fd)
    try:
        fig.savefig(tmp, format="png", metadata={"Software": None})
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def _nan_for_none(rows: Sequence[Dict[str, Any]], key: str) -> List[float]:
    return [r.get(key) if r.get(key) is not None else float("nan") for r in rows]


def _plot_one_axis(ax: Any, spec: Dict[str, Any], rows: Sequence[Dict[str, Any]]) -> None:
    """Stages and the smallest ε against the axis, the planned points circled."""
    x = [p[0] for p in spec["points"]]
    stages = _nan_for_none(rows, "stages")
    ok = [r.get("outcome") == "planned" for r in rows]
    ax.plot(x, stages, "o-", color="#3060a0", label="stages")
    ax.set_xlabel(spec["paths"][0])
    ax.set_ylabel("stages", color="#3060a0")
    ax2 = ax.twinx()
    ax2.plot(x, _nan_for_none(rows, "min_epsilon"), "s--", color="#c06020", label="smallest ε")
    ax2.set_ylabel("smallest ε", color="#c06020")
    ax.scatter([xi for xi, o in zip(x, ok) if o], [s for s, o in zip(stages, ok) if o],
               s=80, facecolors="none", edgecolors="k", label="planned")
    ax.legend(loc="upper left")


def _plot_two_axes(fig: Any, ax: Any, spec: Dict[str, Any],
                   rows: Sequence[Dict[str, Any]]) -> None:
    """The map over the two axes: planned points coloured by ε, every other outcome its
    own mark."""
    x = [p[0] for p in spec["points"]]
    y = [p[1] for p in spec["points"]]
    eps = _nan_for_none(rows, "min_epsilon")
    ok = [r.get("outcome") == "planned" for r in rows]
    sc = ax.scatter([xi for xi, o in zip(x, ok) if o], [yi for yi, o in zip(y, ok) if o],
                    c=[e for e, o in zip(eps, ok) if o], cmap="viridis", s=120, marker="s",
                    label=f"planned ({sum(ok)}; colour: smallest ε)")
    for outcome, mark, colour, label in (
            ("no_plan", "x", "#c02020", "no plan"),
            ("input_error", "P", "#909090", "task refused (input_error)"),
            ("run_failed", "v", "#e08000", "run failed"),
            ("internal_error", "*", "#000000", "internal error")):
        at = [(xi, yi) for xi, yi, r in zip(x, y, rows) if r.get("outcome") == outcome]
        if at:
            ax.scatter([a for a, _ in at], [b for _, b in at], marker=mark, color=colour,
                       s=70, label=f"{label} ({len(at)})")
    fig.colorbar(sc, ax=ax, label="smallest ε")
    ax.set_xlabel(spec["paths"][0])
    ax.set_ylabel(spec["paths"][1])
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2, fontsize="small",
              frameon=False)


def sweep(spec_or_path: Any, out: Optional[str] = None, client: Any = None,
          workers: Optional[int] = None, resume: bool = False, batch: bool = True,
          worker_start: Optional[str] = None) -> List[Dict[str, Any]]:
    """The sweep of :func:`fingergait.sweep`, whose docstring states the parameters; returns
    the table as a list of dicts (:func:`frame` makes fg.sweep's DataFrame of it). Raises
    SweepError (fg.sweep's InputError) for a file wrong as a whole, and KeyboardInterrupt,
    every finished point kept, for Ctrl-C. batch=False sends every point as a task of its
    own (the results are the same byte for byte); worker_start is how the embedded cluster
    starts its workers (:func:`_cluster_settings`)."""
    spec = load_spec(spec_or_path)
    n = len(spec["points"])
    results: List[Optional[Dict[str, Any]]] = [None] * n
    payloads = _payloads(spec)
    if out is not None:
        out = os.fspath(out)
        if os.path.exists(out) and not os.path.isdir(out):
            raise SweepError(f"--out: {out!r} exists and is not a directory")
        os.makedirs(out, exist_ok=True)
        _clean(out)
        if resume:
            for p in payloads:
                stored = _stored(out, p["point"], p["task_yaml"])
                if stored is not None:
                    results[p["point"]] = stored["row"]
    todo = [p for p in payloads if results[p["point"]] is None]
    if out is not None and todo:
        # results.csv, sweep.json and sweep.png are of a finished sweep: until this one has
        # finished, there are none.
        for name in ("results.csv", "sweep.json", "sweep.png"):
            with contextlib.suppress(FileNotFoundError):
                os.unlink(os.path.join(out, name))
    t0 = time.perf_counter()
    counts = collections.Counter(r["outcome"] for r in results if r is not None)
    bar = _progress(n, n - len(todo))
    address = "in-process"
    n_workers = 0
    timing: Dict[str, float] = {"t0": t0}
    interrupt = _Interrupt()

    def finished(result: Dict[str, Any]) -> None:
        with interrupt.deferred():
            if out is not None:
                _store(out, result)
            results[result["point"]] = result["row"]
        counts[result["row"]["outcome"]] += 1
        if bar is not None:
            bar.set_postfix(collections.OrderedDict(
                planned=counts["planned"], failed=sum(counts.values()) - counts["planned"]),
                refresh=False)
            bar.update(1)

    interrupted = False
    prefetch = _FigurePrefetch(out is not None and _figure_spec(spec) is not None)
    with interrupt:
        try:
            with contextlib.ExitStack() as cluster:
                if client is None and workers == 0:
                    timing["points_start"] = time.perf_counter()
                    prefetch.running(1)
                    for p in todo:
                        finished(run_point(p))
                elif todo or client is not None:
                    if client is None:
                        n_workers = workers or os.cpu_count() or 1
                        client = cluster.enter_context(_embedded_cluster(n_workers, worker_start))
                    else:
                        n_workers = len(client.scheduler_info().get("workers", {}))
                    address = client.scheduler.address
                    timing["points_start"] = time.perf_counter()
                    _schedule(client, todo, spec["what"], batch, n_workers, finished,
                              prefetch.running)
                timing["points_end"] = time.perf_counter()
                if bar is not None:  # the bar's line ends with the points, not the close
                    bar.close()
        except KeyboardInterrupt:
            interrupted = True
        finally:
            if bar is not None:  # interrupted (closing it again does nothing)
                bar.close()
        wall = time.perf_counter() - t0
        if out is not None and not interrupted:
            try:
                with interrupt.deferred():  # every point finished: the sweep's own files
                    rows = list(results)
                    _write_atomic(os.path.join(out, "results.csv"), results_csv(spec, rows))
                    _write_atomic(os.path.join(out, "sweep.json"),
                                  _sweep_json(spec, rows, wall, n_workers, address, timing))
                    prefetch.join()
                    _figure(spec, rows, os.path.join(out, "sweep.png"))
            except KeyboardInterrupt:
                interrupted = True
    if interrupted:
        done = sum(r is not None for r in results)
        raise KeyboardInterrupt(f"{done} of {n} points finished and kept")
    return _table(spec, results)


def _table(spec: Dict[str, Any],
           results: Sequence[Optional[Dict[str, Any]]]) -> List[Dict[str, Any]]:
    """The rows of fg.sweep's table: the point, its axis values, then results.csv's columns."""
    table = []
    for k, row in enumerate(results):
        entry: Dict[str, Any] = {"point": k}
        entry.update(dict(zip(spec["paths"], spec["points"][k])))
        entry.update({c: (row or {}).get(c) for c in COLUMNS_AFTER_AXES})
        table.append(entry)
    return table


def frame(table: List[Dict[str, Any]]) -> Any:
    """fg.sweep's result: the table as a pandas DataFrame where pandas is installed (the
    command, which needs none, does not import it)."""
    try:
        import pandas as pd
    except ImportError:  # pandas is optional
        return table
    return pd.DataFrame(table)


@contextlib.contextmanager
def _embedded_cluster(n_workers: int, worker_start: Optional[str]):
    """A client of a LocalCluster of n_workers processes, one thread each, on 127.0.0.1,
    closed with its workers on leaving (Ctrl-C included). It has its own scratch space (not
    a /tmp/dask-worker-space other clusters share and purge) and no dashboard; the
    scheduler's HTTP server is on a free port of 127.0.0.1. Dask's logs below CRITICAL are
    silenced: what concerns the user the sweep reports itself (each point's outcome, a
    failure in one line), and the errors Dask logs when the cluster is closed under running
    points after Ctrl-C ("Scheduler was unaware of this worker", "Couldn't gather keys")
    are of the teardown, not of the sweep."""
    from distributed import Client, LocalCluster
    scratch = tempfile.mkdtemp(prefix="fingergait-sweep-")
    try:
        with _cluster_settings(worker_start):
            with _sigint_ignored():
                cluster = LocalCluster(
                    n_workers=n_workers, threads_per_worker=1, processes=True,
                    host="127.0.0.1", dashboard_address="127.0.0.1:0",
                    scheduler_kwargs={"dashboard": False}, local_directory=scratch,
                    silence_logs=logging.CRITICAL)
            try:
                with Client(cluster) as client:
                    # Dask finds the source of the code that submits each task for the
                    # dashboard's list of computations, which this cluster has not; the first
                    # lookup resolves the file of every module loaded (0.1 s, in the points).
                    client._get_computation_code = lambda *args, **kwargs: "<fingergait sweep>"
                    yield client
            finally:
                with _sigint_ignored():  # a second Ctrl-C must not leave the workers behind
                    cluster.close()
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
        _stop_resource_tracker()


@contextlib.contextmanager
def _cluster_settings(start: Optional[str]):
    """Dask's settings while the embedded cluster lives (a killed worker is started again
    under them). Its processes do not run Dask's statistical profiler, a thread in each that
    samples the stacks every 10 ms for the dashboard, which this cluster has not (2 % of the
    points' time on two workers). Its workers are started by the multiprocessing method
    start, or Dask's configured one (spawn by default) where None.

    With "fork" a worker is a copy of this process, which has imported everything a point
    needs: no interpreter to start, nothing to import again, and pandas left out of Dask's
    version report, which would import it in every process of the cluster (the scheduler's
    on the first worker's registration) only to print its version, where the workers are
    this process and no pandas object travels. Only a process that knows its own threads
    should fork: the command's, not a user's (sweep's default)."""
    import dask
    from distributed import versions
    settings: Dict[str, Any] = {"distributed.worker.profile.enabled": False}
    if start is not None:
        settings["distributed.worker.multiprocessing-method"] = start
    kept = list(versions.optional_packages)
    if start == "fork":
        versions.optional_packages[:] = [p for p in kept if p[0] != "pandas"]
    try:
        with dask.config.set(settings):
            yield
    finally:
        versions.optional_packages[:] = kept


def _schedule(client: Any, todo: Sequence[Dict[str, Any]], what: str, batch: bool,
              n_workers: int, finished: Any, running: Any = None) -> None:
    """Sends the points to the cluster and hands each result to finished as it arrives. Two
    tasks per worker are out at a time, one running and one waiting (so that batches are
    cut from the durations of the points before them, and Ctrl-C has little to cancel);
    unbatched, all at once. running(n), where given, is told how many tasks can be running
    (those out, up to one a worker). A killed worker's tasks are run again by Dask
    (retries)."""
    from distributed import as_completed
    running = running or (lambda points: None)
    batcher = _Batcher(todo, what, batch)
    pending = as_completed()
    futures: Dict[str, Any] = {}
    checked = time.monotonic()
    try:
        def fill() -> None:
            # Unbatched, every point is sent at once (nothing to learn from the first).
            window = 2 * max(n_workers, 1) if batch else len(todo)
            singles: List[Dict[str, Any]] = []
            while batcher.queue and len(futures) + len(singles) < window:
                points = batcher.take(n_workers)
                if len(points) == 1:
                    singles.append(points[0])
                    continue
                key = _task_key(points)
                futures[key] = client.submit(run_batch, points, key=key, pure=False, retries=3)
                pending.add(futures[key])
            if singles:  # one message for them all
                for future in client.map(run_point, singles, key=[_task_key([p]) for p in singles],
                                         pure=False, retries=3):
                    futures[future.key] = future
                    pending.add(future)

        fill()
        running(min(len(futures), n_workers))
        for future in pending:
            got = future.result()
            del futures[future.key]
            for result in (got if isinstance(got, list) else [got]):
                finished(result)
                batcher.finished(result["row"]["wall_s"])
            if time.monotonic() - checked > 1.0:  # a cluster that grows gets more work out
                checked = time.monotonic()
                n_workers = max(1, len(client.scheduler_info().get("workers", {})))
            fill()
            running(min(len(futures), n_workers))
    finally:
        if futures:  # interrupted: what is still out is cancelled, not left to run
            with contextlib.suppress(Exception):
                client.cancel(list(futures.values()), force=True)


class _ArgumentParser(argparse.ArgumentParser):
    """argparse's, with a wrong command line as one line (the CLI's bad-input contract)."""

    def error(self, message: str):  # type: ignore[override]
        print(f"fingergait: sweep: {message} (fingergait sweep --help)", file=sys.stderr)
        raise SystemExit(2)


def main(argv: Optional[Sequence[str]] = None) -> int:
    ap = _ArgumentParser(prog="fingergait sweep",
                         description="Plan, run or test every point of a sweep on Dask")
    ap.add_argument("sweep", help="SWEEP.yaml")
    ap.add_argument("--out", required=True, help="Output directory")
    ap.add_argument("--scheduler", help="A Dask scheduler's address (tcp://HOST:PORT); "
                    "default: an embedded LocalCluster on 127.0.0.1")
    ap.add_argument("--workers", type=int, help="The embedded cluster's worker processes "
                    "(default: the cores; 0: one after the other in this process)")
    ap.add_argument("--resume", action="store_true", help="Skip the points already in --out")
    try:
        args = ap.parse_args(argv)
    except SystemExit as e:
        return 2 if e.code else 0
    if args.workers is not None and args.workers < 0:
        print(f"fingergait: --workers: must be ≥ 0, got {args.workers}", file=sys.stderr)
        return 2
    client = None
    try:
        if args.scheduler:
            from distributed import Client
            client = Client(args.scheduler, timeout=10)
        # This process's threads are its own (Dask's, the bar's): its workers can be forks.
        rows = sweep(args.sweep, out=args.out, client=client, workers=args.workers,
                     resume=args.resume, worker_start="fork")
    except SweepError as e:
        print(f"fingergait: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as e:
        print(f"fingergait: interrupted; {e}; --resume runs the rest", file=sys.stderr)
        return 130
    except OSError as e:
        print(f"fingergait: {e}", file=sys.stderr)
        return 2
    finally:
        if client is not None:
            client.close()
    counts = {o: sum(r["outcome"] == o for r in rows) for o in OUTCOMES}
    print(f"{args.sweep}: {len(rows)} points: " +
          ", ".join(f"{v} {k}" for k, v in counts.items() if v) + f"; wrote {args.out}/results.csv")
    return 0


if __name__ == "__main__":
    sys.exit(main())
