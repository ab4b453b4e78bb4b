"""The sweep itself: the points not yet on disk run in-process, on the embedded cluster or on
a given one; each written as it completes, the sweep's own files at the end."""
from __future__ import annotations

import collections
import contextlib
import os
import sys
import time
from typing import Any, Dict, List, Optional

from .cluster import embedded_cluster
from .figure import FigurePrefetch, draw_figure, figure_spec
from .interrupt import Interrupt
from .point import run_point
from .results import result_table, results_csv, sweep_json
from .schedule import schedule
from .spec import SweepError, load_spec, point_payloads
from .store import clean, store, stored_result, write_atomic

def progress(total: int, done: int):
    """The progress bar on standard error (tqdm), or None without tqdm."""
    try:
        from tqdm import tqdm
        return tqdm(total=total, initial=done, unit="point", file=sys.stderr, dynamic_ncols=True,
                    disable=None, desc="sweep")
    except ImportError:  # tqdm is optional
        return None


def sweep(spec_or_path: Any, out: Optional[str] = None, client: Any = None,
          workers: Optional[int] = None, resume: bool = False, batch: bool = True,
          worker_start: Optional[str] = None) -> List[Dict[str, Any]]:
    """The sweep of :func:`fingergait.sweep`, whose docstring states the parameters; returns
    the table as a list of dicts (:func:`frame` makes fg.sweep's DataFrame of it). Raises
    SweepError (fg.sweep's InputError) for a file wrong as a whole, and KeyboardInterrupt,
    every finished point kept, for Ctrl-C. batch=False sends every point as a task of its
    own (the results are the same byte for byte); worker_start is how the embedded cluster
    starts its workers (:func:`.cluster.cluster_settings`)."""
    spec = load_spec(spec_or_path)
    n = len(spec["points"])
    results: List[Optional[Dict[str, Any]]] = [None] * n
    payloads = point_payloads(spec)
    if out is not None:
        out = os.fspath(out)
        if os.path.exists(out) and not os.path.isdir(out):
            raise SweepError(f"--out: {out!r} exists and is not a directory")
        os.makedirs(out, exist_ok=True)
        clean(out)
        if resume:
            for p in payloads:
                stored = stored_result(out, p["point"], p["task_yaml"])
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
    bar = progress(n, n - len(todo))
    address = "in-process"
    n_workers = 0
    timing: Dict[str, float] = {"t0": t0}
    interrupt = Interrupt()

    def finished(result: Dict[str, Any]) -> None:
        with interrupt.deferred():
            if out is not None:
                store(out, result)
            results[result["point"]] = result["row"]
        counts[result["row"]["outcome"]] += 1
        if bar is not None:
            bar.set_postfix(collections.OrderedDict(
                planned=counts["planned"], failed=sum(counts.values()) - counts["planned"]),
                refresh=False)
            bar.update(1)

    interrupted = False
    prefetch = FigurePrefetch(out is not None and figure_spec(spec) is not None)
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
                        client = cluster.enter_context(embedded_cluster(n_workers, worker_start))
                    else:
                        n_workers = len(client.scheduler_info().get("workers", {}))
                    address = client.scheduler.address
                    timing["points_start"] = time.perf_counter()
                    schedule(client, todo, spec["what"], batch, n_workers, finished,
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
                    write_atomic(os.path.join(out, "results.csv"), results_csv(spec, rows))
                    write_atomic(os.path.join(out, "sweep.json"),
                                  sweep_json(spec, rows, wall, n_workers, address, timing))
                    prefetch.join()
                    draw_figure(spec, rows, os.path.join(out, "sweep.png"))
            except KeyboardInterrupt:
                interrupted = True
    if interrupted:
        done = sum(r is not None for r in results)
        raise KeyboardInterrupt(f"{done} of {n} points finished and kept")
    return result_table(spec, results)
