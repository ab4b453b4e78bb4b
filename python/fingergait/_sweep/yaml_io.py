"""YAML read and written as the C++ reader reads it (a YAML 1.2 core schema): the sweep file, its
task and the points' task text."""
from __future__ import annotations

import math
import re
from typing import Any

import yaml

from .results import number


# YAML read and written with the scalars the C++ reader has (record/src/yaml_fields.cpp, a
# YAML 1.2 core schema): numbers as std::from_chars reads them (7e-1, 1e3, .5 and 5. are
# numbers; 1_000, 0x1A, 1:30 are not, and 017 is 17), true and false the only booleans, ~,
# null and an empty value null, and nothing else resolved (no dates, no merge keys). PyYAML's
# default is YAML 1.1, whose 7e-1 is a string and yes a boolean, so a sweep file would read
# otherwise than a task file with the same text. libyaml's parser and emitter where PyYAML
# has them (a few times faster: a point's task text is written by the client and read on the
# worker); the resolvers are Python's either way.

_INT = re.compile(r"^[-+]?[0-9]+$")
_FLOAT = re.compile(r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
                    r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$")
_BOOL = re.compile(r"^(?:true|false)$")
_NULL = re.compile(r"^(?:~|null|Null|NULL|)$")
_RESOLVERS = (("tag:yaml.org,2002:bool", _BOOL, list("tf")),
              ("tag:yaml.org,2002:int", _INT, list("-+0123456789")),
              ("tag:yaml.org,2002:float", _FLOAT, list("-+0123456789.")),
              ("tag:yaml.org,2002:null", _NULL, ["~", "n", "N", ""]))


def _with_core_schema(cls: Any) -> Any:
    """cls with the resolvers above instead of YAML 1.1's (the int before the float, which
    also matches a whole number)."""
    cls.yaml_implicit_resolvers = {}
    for tag, pattern, first in _RESOLVERS:
        cls.add_implicit_resolver(tag, pattern, first)
    return cls


def _construct_int(loader: Any, node: Any) -> int:
    text = loader.construct_scalar(node)
    if not _INT.match(text):  # an explicit !!int of another form (0x1A)
        raise yaml.constructor.ConstructorError(None, None, f"not a whole number: {text!r}",
                                                node.start_mark)
    return int(text, 10)


def _construct_float(loader: Any, node: Any) -> float:
    text = loader.construct_scalar(node)
    if not _FLOAT.match(text):
        raise yaml.constructor.ConstructorError(None, None, f"not a number: {text!r}",
                                                node.start_mark)
    lower = text.lower()
    if lower.endswith(".inf"):
        return -math.inf if lower.startswith("-") else math.inf
    return math.nan if lower == ".nan" else float(text)


@_with_core_schema
class Loader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):  # type: ignore[misc]
    """yaml.load's Loader for sweep files, tasks and a point's task text."""


Loader.add_constructor("tag:yaml.org,2002:int", _construct_int)
Loader.add_constructor("tag:yaml.org,2002:float", _construct_float)


def _represent_float(dumper: Any, x: float) -> Any:
    """A float as :func:`.results.number` writes it, .inf, -.inf and .nan as YAML has them;
    45.0 as 45, plain (which reads as a whole number, as a number to the C++ reader, which
    refuses tags)."""
    if math.isfinite(x):
        text = number(x)
    else:
        text = ".nan" if math.isnan(x) else (".inf" if x > 0 else "-.inf")
    tag = "tag:yaml.org,2002:int" if _INT.match(text) else "tag:yaml.org,2002:float"
    return dumper.represent_scalar(tag, text)


@_with_core_schema
class Dumper(getattr(yaml, "CSafeDumper", yaml.SafeDumper)):  # type: ignore[misc]
    """yaml.dump's Dumper for a point's task text: a string that the reader would take for
    a number, a boolean or null ('7e-1', 'true', '') quoted, and none other."""


Dumper.add_representer(float, _represent_float)
