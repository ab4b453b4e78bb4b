"""The axes' dotted paths into a task (``mu``, ``goal.rotation_deg``, ``hand.fingers[*].base``,
``object.b``): parsed into steps, compared, and a value written at one."""
from __future__ import annotations

import copy
import os
import re
from typing import Any, Dict, List, Union

from ..errors import InputError
from .results import number


# The object SPEC's parameters by name, in the SPEC's order (core/curve.h).
SHAPE_PARAMETERS = {"ellipse": ("a", "b"), "circle": ("r",), "superellipse": ("a", "b", "p")}

_STEP = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)((?:\[(?:\d+|\*)\])*)$")
Step = Union[str, int]


class AxisValueError(InputError):
    """An axis value that cannot be written into the task at a point (a parameter of the
    object SPEC that is not a number): that point's input_error row; the sweep goes on."""


def steps(path: str) -> List[Step]:
    """The path's steps: keys, list indices and "*" for every item (KeyError with a reason
    for a part that is none of key, key[index], key[*])."""
    out: List[Step] = []
    for part in path.split("."):
        m = _STEP.match(part)
        if not m:
            raise KeyError(f"{part!r} is not a key or key[index]")
        out.append(m.group(1))
        out += [int(i) if i != "*" else "*" for i in re.findall(r"\[(\d+|\*)\]", m.group(2))]
    return out


def _same(a: Step, b: Step) -> bool:
    return a == b or (a == "*" and isinstance(b, int)) or (b == "*" and isinstance(a, int))


def overlap(a: str, b: str) -> bool:
    """Whether writing at one path writes at the other too: one leads to the other (mu and
    mu, object and object.a, hand.fingers[*].base and hand.fingers[0].base)."""
    sa, sb = steps(a), steps(b)
    return all(_same(x, y) for x, y in zip(sa, sb))


def leads_to(named: str, path: str) -> bool:
    """Whether the key path the loader named (hand.fingers[0].bass) is path (or [*] of it)
    or on the way to it."""
    try:
        sn, sp = steps(named), steps(path)
    except KeyError:
        return False
    return len(sn) <= len(sp) and all(x == y or (y == "*" and isinstance(x, int))
                                      for x, y in zip(sn, sp))


def points_beside(value: Any, folder: str) -> Any:
    """An object SPEC points:FILE with FILE relative made absolute from folder (a sweep
    file's or a task file's), so that the point's task reads it from anywhere; any other
    value as it is."""
    if isinstance(value, str) and value.startswith("points:") and \
            not os.path.isabs(value[len("points:"):]):
        return "points:" + os.path.join(folder, value[len("points:"):])
    return value


def _described(value: Any) -> str:
    """A value as the loader describes it in "must be a number, got ..."."""
    if value is None:
        return "nothing (null)"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return f"the string {value!r}"
    return "a list" if isinstance(value, list) else "a map"


def _apply_parameter(task: Dict[str, Any], path: str, value: Any) -> None:
    """Writes a number as a parameter of the object SPEC string (object.a, ...)."""
    name = path.split(".")[1]
    spec = task.get("object")
    if not isinstance(spec, str) or ":" not in spec:
        raise KeyError("the task has no object SPEC")
    kind, args = spec.split(":", 1)
    names = SHAPE_PARAMETERS.get(kind)
    if names is None or name not in names:
        raise KeyError(f"{kind} has no parameter {name!r}" +
                       (f" (it has {', '.join(names)})" if names else ""))
    numbers = args.split(",")
    if len(numbers) != len(names):
        raise KeyError(f"the task's object {spec!r} has not the {len(names)} numbers of {kind}")
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise AxisValueError(f"{path}: must be a number, got {_described(value)}")
    numbers[names.index(name)] = number(value)
    task["object"] = kind + ":" + ",".join(numbers)


def apply(task: Dict[str, Any], path: str, value: Any) -> bool:
    """Writes value at the dotted path into task; whether that added a key the task had not
    (KeyError with a reason for a bad path, AxisValueError for a value that cannot be
    written there)."""
    parts = path.split(".")
    if parts[0] == "object" and len(parts) == 2:  # a parameter of the SPEC string
        _apply_parameter(task, path, value)
        return False
    path_steps = steps(path)
    added = False
    targets: List[Any] = [task]  # the nodes the path has reached ([*]: every item)
    for n, step in enumerate(path_steps):
        last = n == len(path_steps) - 1
        nxt: List[Any] = []
        for node in targets:
            if step == "*":
                if not isinstance(node, list):
                    raise KeyError("[*] of something that is not a list")
                keys: List[Any] = list(range(len(node)))
            elif isinstance(step, int):
                if not isinstance(node, list) or step >= len(node):
                    raise KeyError(f"no [{step}] there")
                keys = [step]
            else:
                if not isinstance(node, dict):
                    raise KeyError(f"{step!r} of something that is not a map")
                if step not in node:
                    added = True
                    if not last:
                        node[step] = {}
                keys = [step]
            for k in keys:
                if last:
                    node[k] = copy.deepcopy(value)
                else:
                    nxt.append(node[k])
        targets = nxt
    return added
