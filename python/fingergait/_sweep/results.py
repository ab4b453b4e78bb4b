"""The sweep's tables: results.csv (every number in shortest round-trip form,
a whole number as its digits), sweep.json, and fg.sweep's table."""
from __future__ import annotations

import json
import math
from typing import Any, Dict, List, Optional, Sequence

OUTCOMES = ("planned", "no_plan", "run_failed", "input_error", "internal_error")
COLUMNS_AFTER_AXES = ("outcome", "stages", "rolls", "gaits", "slides", "min_epsilon", "mu_margin",
                      "rotation_deg", "message", "simulated_rows", "wall_s", "worker")


# ---- numbers as text: one text for one value whichever way it was given (45, 45.0 and a
# range's 45.0 all write 45), the form the C++ writes (core/io.h: format_double,
# std::to_chars), a whole number as its digits ----

def shortest(x: float) -> str:
    """x as std::to_chars writes it: the shortest digits that read back as x (Python's repr
    has the same), in fixed or scientific notation, whichever is shorter (fixed on a tie):
    45.0 -> '45', 0.25 -> '0.25', 1e-4 -> '1e-04', 1e22 -> '1e+22'."""
    if not math.isfinite(x):
        return "nan" if math.isnan(x) else ("inf" if x > 0 else "-inf")
    sign = "-" if math.copysign(1.0, x) < 0 else ""
    mantissa, _, exponent = repr(abs(x)).partition("e")
    whole, _, fraction = mantissa.partition(".")
    digits = (whole + fraction).lstrip("0")
    # The decimal point falls after `point` of the digits (negative: zeros before them).
    point = len(whole) + int(exponent or 0) - (len(whole + fraction) - len(digits))
    digits = digits.rstrip("0")
    if not digits:
        return sign + "0"
    if point >= len(digits):  # a whole number: its exact digits, as %f would write them
        fixed = str(int(abs(x)))
    elif point > 0:
        fixed = digits[:point] + "." + digits[point:]
    else:
        fixed = "0." + "0" * -point + digits
    e = point - 1
    scientific = (digits[0] + ("." + digits[1:] if len(digits) > 1 else "") +
                  ("e-" if e < 0 else "e+") + f"{abs(e):02d}")
    return sign + (fixed if len(fixed) <= len(scientific) else scientific)


WHOLE_BELOW = 2.0 ** 53  # every whole number below this in magnitude is exact in a double


def number(x: Any) -> str:
    """A number's text (a bool as true or false, anything else as str); '' for none. A
    whole number below 2**53 in magnitude, int or float, is its digits (which also the
    C++ reader's whole-number fields take), 100000.0 '100000' where std::to_chars writes
    '1e+05'; any other float as :func:`shortest` writes it."""
    if x is None:
        return ""
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, int):
        return str(x)
    if isinstance(x, float):
        if x.is_integer() and abs(x) < WHOLE_BELOW and math.copysign(1.0, x) > 0:
            return str(int(x))
        return shortest(x)
    return str(x)


def value_text(v: Any) -> str:
    """An axis value or a cell as text: a number as :func:`number` writes it, a
    string as it is, a list or map (hand.fingers[*].base's [0, 7, -90]) in YAML's flow style
    with its numbers so and its strings quoted."""
    if isinstance(v, str):
        return v
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_inner(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{_inner(k)}: {_inner(x)}" for k, x in v.items()) + "}"
    return number(v)


def _inner(v: Any) -> str:
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    return "null" if v is None else value_text(v)


def results_csv(spec: Dict[str, Any], rows: Sequence[Dict[str, Any]]) -> str:
    """results.csv's text: the point, one column per axis, then COLUMNS_AFTER_AXES."""
    def cell(v: Any) -> str:
        text = value_text(v)
        if any(c in text for c in ',"\n'):
            text = '"' + text.replace('"', '""').replace("\n", " ") + '"'
        return text

    lines = [",".join(["point"] + [cell(p) for p in spec["paths"]] + list(COLUMNS_AFTER_AXES))]
    for k, row in enumerate(rows):
        vals = [str(k)] + [cell(v) for v in spec["points"][k]]
        vals += [cell(row.get(c)) for c in COLUMNS_AFTER_AXES]
        lines.append(",".join(vals))
    return "\n".join(lines) + "\n"


def sweep_json(spec: Dict[str, Any], rows: Sequence[Dict[str, Any]], wall: float, workers: int,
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


def result_table(spec: Dict[str, Any],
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
