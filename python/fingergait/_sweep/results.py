"""The sweep's tables: results.csv (every number in shortest round-trip form), sweep.json,
and fg.sweep's table."""
from __future__ import annotations

import json
import math
from typing import Any, Dict, List, Optional, Sequence

OUTCOMES = ("planned", "no_plan", "run_failed", "input_error", "internal_error")
COLUMNS_AFTER_AXES = ("outcome", "stages", "rolls", "gaits", "slides", "min_epsilon", "mu_margin",
                      "rotation_deg", "message", "simulated_rows", "wall_s", "worker")


def number(x: Any) -> str:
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


def results_csv(spec: Dict[str, Any], rows: Sequence[Dict[str, Any]]) -> str:
    """results.csv's text: the point, one column per axis, then COLUMNS_AFTER_AXES."""
    def cell(v: Any) -> str:
        text = number(v) if not isinstance(v, str) else v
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
