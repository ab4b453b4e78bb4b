"""The sweep file: read, checked, and cut into points (each the task with its axis values
written in, as the YAML text a worker is sent)."""
from __future__ import annotations

import copy
import itertools
import math
import os
import re
from typing import Any, Dict, List, Tuple

import numpy as np
import yaml

# libyaml's loader and dumper where PyYAML has them (a point's task text is parsed on the
# worker and written by the client, a few times faster than in Python; the two write the
# same text for a task).
Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
Dumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)

# The object SPEC's parameters by name, in the SPEC's order (core/curve.h).
SHAPE_PARAMETERS = {"ellipse": ("a", "b"), "circle": ("r",), "superellipse": ("a", "b", "p")}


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


def point_payloads(spec: Dict[str, Any]) -> List[Dict[str, Any]]:
    """What each point is sent as: its id, what to do, and its task as YAML text."""
    return [{"point": k, "what": spec["what"],
             "task_yaml": yaml.dump(point_task(spec, k), Dumper=Dumper, sort_keys=False)}
            for k in range(len(spec["points"]))]
