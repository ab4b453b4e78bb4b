"""Points out to the cluster, results in: short points batched into tasks, a window of tasks
out per worker, a killed worker's tasks run again."""
from __future__ import annotations

import collections
import contextlib
import math
import time
from typing import Any, Dict, List, Optional, Sequence

import numpy as np

from .point import run_batch, run_point

# Points shorter than BATCH_BELOW_S are sent in batches of about BATCH_S each: a Dask task
# costs the scheduler and the client about a millisecond whatever it does.
BATCH_BELOW_S = 0.05
BATCH_S = 0.2
# An fc point: its task read by the C++ loader (a few ms) and one fg.fc.
FC_GUESS_S = 0.005
# The finished points whose median is the estimate: one point is no estimate (a plan sweep's
# first to finish is often one without a plan, found in a few ms, among points of 0.1-0.5 s).
ESTIMATE_FROM = 3


class Batcher:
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


def task_key(batch: Sequence[Dict[str, Any]]) -> str:
    """A task's key, from its point ids: fingergait-point-ID, or fingergait-points-FIRST-LAST
    for a batch (consecutive points of those still to run)."""
    first, last = batch[0]["point"], batch[-1]["point"]
    return f"fingergait-point-{first}" if len(batch) == 1 else f"fingergait-points-{first}-{last}"


def schedule(client: Any, todo: Sequence[Dict[str, Any]], what: str, batch: bool,
              n_workers: int, finished: Any, running: Any = None) -> None:
    """Sends the points to the cluster and hands each result to finished as it arrives. Two
    tasks per worker are out at a time, one running and one waiting (so that batches are
    cut from the durations of the points before them, and Ctrl-C has little to cancel);
    unbatched, all at once. running(n), where given, is told how many tasks can be running
    (those out, up to one a worker). A killed worker's tasks are run again by Dask
    (retries)."""
    from distributed import as_completed
    running = running or (lambda points: None)
    batcher = Batcher(todo, what, batch)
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
                key = task_key(points)
                futures[key] = client.submit(run_batch, points, key=key, pure=False, retries=3)
                pending.add(futures[key])
            if singles:  # one message for them all
                for future in client.map(run_point, singles, key=[task_key([p]) for p in singles],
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
