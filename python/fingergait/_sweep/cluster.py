"""The embedded cluster: a LocalCluster of worker processes on 127.0.0.1, its settings, and
its processes' signals and resource tracker."""
from __future__ import annotations

import contextlib
import logging
import shutil
import signal
import tempfile
import threading
from typing import Any, Dict, Optional

@contextlib.contextmanager
def sigint_ignored():
    """SIGINT ignored while the embedded cluster starts its worker processes, which inherit
    it: Ctrl-C at a terminal reaches the whole process group, and the client, not each
    worker, is to stop the sweep (it then closes the cluster)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


def stop_resource_tracker() -> None:
    """Ends multiprocessing's resource tracker, which the embedded cluster's worker processes
    started, and waits for it: else it outlives the sweep's process for a moment, the last
    process of the sweep's still running when the command has ended."""
    try:
        from multiprocessing import resource_tracker
        stop = getattr(resource_tracker._resource_tracker, "_stop", None)
        if stop is not None:
            stop()
    except Exception:  # a private interface of multiprocessing: where it differs, it exits alone
        pass


@contextlib.contextmanager
def embedded_cluster(n_workers: int, worker_start: Optional[str]):
    """A client of a LocalCluster of n_workers processes, one thread each, on 127.0.0.1,
    closed with its workers on leaving (Ctrl-C included). It has its own scratch space (not
    a /tmp/dask-worker-space other clusters share and purge) and no dashboard; the
    scheduler's HTTP server is on a free port of 127.0.0.1. Dask's logs below CRITICAL are
    silenced: what concerns the user the sweep reports itself (each point's outcome, a
    failure in one line), and the errors Dask logs when the cluster is closed under running
    points after Ctrl-C ("Scheduler was unaware of this worker", "Couldn't gather keys")
    are of the teardown, not of the sweep."""
    from distributed import Client, LocalCluster
    scratch = tempfile.mkdtemp(prefix="fingergait-sweep-")
    try:
        with cluster_settings(worker_start):
            with sigint_ignored():
                cluster = LocalCluster(
                    n_workers=n_workers, threads_per_worker=1, processes=True,
                    host="127.0.0.1", dashboard_address="127.0.0.1:0",
                    scheduler_kwargs={"dashboard": False}, local_directory=scratch,
                    silence_logs=logging.CRITICAL)
            try:
                with Client(cluster) as client:
                    # Dask finds the source of the code that submits each task for the
                    # dashboard's list of computations, which this cluster has not; the first
                    # lookup resolves the file of every module loaded (0.1 s, in the points).
                    client._get_computation_code = lambda *args, **kwargs: "<fingergait sweep>"
                    yield client
            finally:
                with sigint_ignored():  # a second Ctrl-C must not leave the workers behind
                    cluster.close()
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
        stop_resource_tracker()


@contextlib.contextmanager
def cluster_settings(start: Optional[str]):
    """Dask's settings while the embedded cluster lives (a killed worker is started again
    under them). Its processes do not run Dask's statistical profiler, a thread in each that
    samples the stacks every 10 ms for the dashboard, which this cluster has not (2 % of the
    points' time on two workers). Its workers are started by the multiprocessing method
    start, or Dask's configured one (spawn by default) where None.

    With "fork" a worker is a copy of this process, which has imported everything a point
    needs: no interpreter to start, nothing to import again, and pandas left out of Dask's
    version report, which would import it in every process of the cluster (the scheduler's
    on the first worker's registration) only to print its version, where the workers are
    this process and no pandas object travels. Only a process that knows its own threads
    should fork: the command's, not a user's (sweep's default)."""
    import dask
    from distributed import versions
    settings: Dict[str, Any] = {"distributed.worker.profile.enabled": False}
    if start is not None:
        settings["distributed.worker.multiprocessing-method"] = start
    kept = list(versions.optional_packages)
    if start == "fork":
        versions.optional_packages[:] = [p for p in kept if p[0] != "pandas"]
    try:
        with dask.config.set(settings):
            yield
    finally:
        versions.optional_packages[:] = kept
