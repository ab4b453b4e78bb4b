"""The sweep file: read (its YAML and its task's as the C++ reads a task's), checked, and cut
into points (each the task with its axis values written in at their paths, as the YAML text
a worker is sent)."""
from __future__ import annotations

import copy
import itertools
import math
import os
import re
from typing import Any, Dict, List, Tuple

import numpy as np
import yaml

from .paths import AxisValueError, apply, leads_to, overlap, points_beside
from .yaml_io import Dumper, Loader


class SweepError(ValueError):
    """A sweep file that is wrong as a whole (exit 2): one line naming the file and field."""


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
        return yaml.load(text, Loader=Loader)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f" line {mark.line + 1}" if mark is not None else ""
        what = getattr(e, "problem", None) or str(e).splitlines()[0]
        raise SweepError(f"{name}{where}: YAML syntax error ({what})") from None


def _read_task(spec: Dict[str, Any], source: str, base: str) -> Tuple[str, Dict[str, Any]]:
    """Which of task and scenario the file gives, and it (read from its file where a path)."""
    if ("task" in spec) == ("scenario" in spec):
        raise _fail(source, "task", "give exactly one of task and scenario")
    which = "task" if "task" in spec else "scenario"
    task = spec[which]
    task_base = base
    if isinstance(task, str):
        path = task if os.path.isabs(task) else os.path.join(base, task)
        task = _read_yaml(path, f"{source}: {which}: {task}")
        task_base = os.path.dirname(os.path.abspath(path))
    if not isinstance(task, dict):
        raise _fail(source, which, "must be a path or a map")
    # A points file named by the task is found from the task's folder, wherever points run.
    if "object" in task:
        task["object"] = points_beside(task["object"], task_base)
    return which, task


def _read_axes(source: str, axes: Any, seed: int,
               task: Dict[str, Any]) -> Tuple[List[str], List[List[Any]], List[int]]:
    """The axes' paths and values, and which of them add a key the task has not (whose
    path the loader is to check)."""
    if not isinstance(axes, list) or not axes:
        raise _fail(source, "axes", "must be a non-empty list")
    paths: List[str] = []
    values: List[List[Any]] = []
    adding: List[int] = []
    for k, axis in enumerate(axes):
        vals = _axis_values(source, k, axis, seed)
        path = axis["path"]
        where = f"axes[{k}].path"
        if not isinstance(path, str) or not path:
            raise _fail(source, where, "must be a dotted path into the task")
        try:
            if apply(copy.deepcopy(task), path, vals[0]):
                adding.append(k)
        except KeyError as e:
            raise _fail(source, where, f"{path}: {e.args[0]}") from None
        except AxisValueError:
            pass  # a value, not the path: that point's row says so
        for j, other in enumerate(paths):
            if overlap(path, other):
                raise _fail(source, where, f"{path}: the same path as axes[{j}]" if path == other
                            else f"{path}: overlaps axes[{j}]'s {other} (one would write over "
                            "the other)")
        paths.append(path)
        values.append(vals)
    return paths, values, adding


_UNKNOWN_KEY = re.compile(r"^<\w+>: (\S+): unknown key(.*)$")


def _check_paths(spec: Dict[str, Any], adding: List[int]) -> None:
    """A path that adds a key the task has not must name a key of the format: the point of
    the axis's first value read by the C++ loader, a path it refuses as an unknown key is
    refused for the whole file (any other refusal is the point's own)."""
    import fingergait as fg
    from .point import read_point
    for k in adding:
        path = spec["paths"][k]
        task = copy.deepcopy(spec["task"])
        apply(task, path, points_beside(spec["points"][0][k], spec["base"])
              if path == "object" else spec["points"][0][k])
        try:
            read_point(task, spec["which"])
        except fg.InputError as e:
            m = _UNKNOWN_KEY.match(str(e).splitlines()[0])
            if m and leads_to(m.group(1), path):
                named = "" if len(m.group(1).split(".")) == len(path.split(".")) else \
                    f"{m.group(1)}: "
                raise _fail(spec["source"], f"axes[{k}].path",
                            f"{path}: {named}not a key of a {spec['which']}{m.group(2)}") \
                    from None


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
    which, task = _read_task(spec, source, base)
    what = spec.get("what", "plan" if which == "task" else "run")
    if what not in ("plan", "run", "fc"):
        raise _fail(source, "what", f"must be plan, run or fc, got {what!r}")
    if what == "plan" and which != "task":
        raise _fail(source, "what", "plan needs a task (with a goal), not a scenario")
    seed = spec.get("seed", 1)
    if not isinstance(seed, int) or isinstance(seed, bool) or seed < 0:
        raise _fail(source, "seed", f"must be a whole number ≥ 0, got {seed!r}")
    paths, values, adding = _read_axes(source, spec.get("axes"), seed, task)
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
    loaded = {"source": source, "which": which, "task": task, "what": what, "paths": paths,
              "points": [list(p) for p in points], "mode": mode, "seed": seed,
              "spec": spec, "base": base}
    _check_paths(loaded, adding)
    return loaded


def point_task(spec: Dict[str, Any], k: int) -> Dict[str, Any]:
    """The task of point k: the sweep's task with the point's axis values written in (a
    points:FILE of the object axis found from the sweep file's folder, as the task's own is
    from the task's). AxisValueError for a value that cannot be written."""
    task = copy.deepcopy(spec["task"])
    for path, value in zip(spec["paths"], spec["points"][k]):
        apply(task, path, points_beside(value, spec["base"]) if path == "object" else value)
    return task


def point_payloads(spec: Dict[str, Any]) -> List[Dict[str, Any]]:
    """What each point is sent as: its id, what to do, whether a task or a scenario, and
    its task as YAML text; or, for a point whose value cannot be written into the task,
    task_yaml None and the error's line (as the loader's would be, after <task> or
    <point>)."""
    payloads = []
    for k in range(len(spec["points"])):
        payload: Dict[str, Any] = {"point": k, "what": spec["what"], "which": spec["which"]}
        try:
            payload["task_yaml"] = yaml.dump(point_task(spec, k), Dumper=Dumper,
                                             sort_keys=False)
        except AxisValueError as e:
            source = "<task>" if spec["which"] == "task" else "<point>"
            payload.update(task_yaml=None, error=f"{source}: {e}")
        payloads.append(payload)
    return payloads
