"""One point, on a Dask worker or in the sweep's own process: plain data in (its task as
YAML text), plain data out (its row and its files' bytes)."""
from __future__ import annotations

import json
import math
import os
import socket
import time
from typing import Any, Dict, List

import yaml

from .spec import Loader

def run_point(payload: Dict[str, Any]) -> Dict[str, Any]:
    """Plans, runs or tests one point (plain data in: its task as YAML text; out: its row and
    its files' bytes). Runs on a Dask worker or in-process."""
    import fingergait as fg  # on the worker

    t0 = time.perf_counter()
    task = yaml.load(payload["task_yaml"], Loader=Loader)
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


def run_batch(payloads: List[Dict[str, Any]]) -> List[Dict[str, Any]]:
    """Several short points as one Dask task: each point's result as :func:`run_point`
    gives it alone (its own wall_s and worker), so a batch changes no byte of any row or
    file."""
    return [run_point(p) for p in payloads]
