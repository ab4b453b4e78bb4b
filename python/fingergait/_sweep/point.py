"""One point, on a Dask worker or in the sweep's own process: plain data in (its task as
YAML text), plain data out (its row and its files' bytes)."""
from __future__ import annotations

import json
import math
import os
import socket
import tempfile
import time
from typing import Any, Dict, List, Optional

import numpy as np
import yaml

from .yaml_io import Dumper, Loader


def read_point(task: Dict[str, Any], which: str, text: Optional[str] = None) -> Any:
    """Reads the point's task as `fingergait plan` or `run` reads a file, raising
    fg.InputError with the C++ loader's message (naming key paths) where it refuses it: a
    sweep's task by the planning task's loader (plan/task.h; None returned), a sweep's
    scenario by the scenario's (the fg.Scenario read; text: the point's YAML text, where
    made)."""
    import fingergait as fg
    if which == "scenario":
        text = text or yaml.dump(task, Dumper=Dumper, sort_keys=False)
        return fg.Scenario(fg._core.scenario_from_yaml(text, "<point>", from_mapping=True))
    fg._core.read_task_text(yaml.dump(task, Dumper=Dumper, sort_keys=False), "<task>",
                            from_mapping=True)
    return None


PLAN_STATS = ("stages", "rolls", "gaits", "slides", "min_epsilon", "mu_margin",
              "simulated_rows")


def run_point(payload: Dict[str, Any]) -> Dict[str, Any]:
    """Plans, runs or tests one point (plain data in: its task as YAML text; out: its row and
    its files' bytes). Runs on a Dask worker or in-process."""
    import fingergait as fg  # on the worker

    t0 = time.perf_counter()
    row: Dict[str, Any] = {"outcome": "", "message": ""}
    files: Dict[str, str] = {}
    try:
        if payload.get("task_yaml") is None:  # a value that could not be written in
            raise fg.InputError(payload["error"])
        files["task.yaml"] = payload["task_yaml"]
        task = yaml.load(payload["task_yaml"], Loader=Loader)
        {"plan": _plan, "run": _run, "fc": _fc}[payload["what"]](payload, task, row, files)
    except fg.InputError as e:
        row["outcome"] = "input_error"
        row["message"] = str(e).splitlines()[0] if str(e) else "input error"
    except Exception as e:  # a bug: its line, and the sweep goes on
        row["outcome"] = "internal_error"
        row["message"] = f"{type(e).__name__}: {e}".splitlines()[0]
    row["wall_s"] = time.perf_counter() - t0
    row["worker"] = f"{socket.gethostname()}:{os.getpid()}"
    return {"point": payload["point"], "row": row, "files": files}


def _plan(payload: Dict[str, Any], task: Dict[str, Any], row: Dict[str, Any],
          files: Dict[str, str]) -> None:
    """The plan of the task: plan.yaml (or partial.yaml) and plan.json, as `fingergait plan`."""
    import fingergait as fg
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
    for key in PLAN_STATS:
        row[key] = s.get(key)
    row["rotation_deg"] = s["rotation"] * 180.0 / math.pi
    stats = {k: v for k, v in s.items() if k != "wall_s"}
    files["plan.json"] = json.dumps(stats, indent=2, sort_keys=True) + "\n"


def _run(payload: Dict[str, Any], task: Dict[str, Any], row: Dict[str, Any],
         files: Dict[str, str]) -> None:
    """The run of the scenario, and its files as `fingergait run --no-frames` writes them
    (scenario.yaml, summary.json, trajectory.csv, view.html)."""
    import fingergait as fg
    # The text is the point's dict written out: messages name key paths, as the axes do,
    # not its lines.
    sc = read_point(task, "scenario", payload["task_yaml"])
    try:
        r = fg.run(sc)
        row["outcome"] = "planned"
    except fg.RunError as e:
        r = e.run
        row["outcome"] = "run_failed"
        row["message"] = str(e)
    row["rotation_deg"] = float(r.summary["final_theta"]) * 180.0 / math.pi
    row["simulated_rows"] = len(r)
    eps = np.asarray(r.epsilon, dtype=float)
    eps = eps[~np.isnan(eps)]
    row["min_epsilon"] = float(eps.min()) if eps.size else None  # as a plan's: every row's
    margin = r.summary.get("mu_margin")
    row["mu_margin"] = float(margin) if isinstance(margin, (int, float)) else None
    with tempfile.TemporaryDirectory(prefix="fingergait-point-") as scratch:
        out = os.path.join(scratch, "run")
        r.write(out, frames=False)
        for name in sorted(os.listdir(out)):
            with open(os.path.join(out, name), encoding="utf-8") as f:
                files[name] = f.read()


def _fc(payload: Dict[str, Any], task: Dict[str, Any], row: Dict[str, Any],
        files: Dict[str, str]) -> None:
    """The force-closure test of the initial contacts, the task read first as the plan or
    the run of it would read it."""
    import fingergait as fg
    which = payload.get("which", "task")
    initial = task.get("initial") or {}
    if which == "task" and isinstance(initial, dict) and "fingers" not in initial:
        raise fg.InputError("<task>: initial.fingers: fc tests the initial contacts, and this "
                            "task gives none (the planner would choose them)")
    read_point(task, which)
    u: List[float] = [f["contact"]["u"] for f in initial["fingers"] if "contact" in f]
    res = fg.fc(task["object"], float(task["mu"]), u)
    row["outcome"] = "planned" if res.force_closure else "no_plan"
    row["min_epsilon"] = float(res.epsilon)
    row["message"] = "" if res.force_closure else "not force-closure"


def run_batch(payloads: List[Dict[str, Any]]) -> List[Dict[str, Any]]:
    """Several short points as one Dask task: each point's result as :func:`run_point`
    gives it alone (its own wall_s and worker), so a batch changes no byte of any row or
    file."""
    return [run_point(p) for p in payloads]
