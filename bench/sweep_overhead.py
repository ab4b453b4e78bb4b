#!/usr/bin/env python3
"""The Dask scheduler's overhead per sweep point (issue 23).

A sweep of N trivial points (`what: fc` over the disk task: one fg.fc of three contacts and
the point's task parsed, tens of microseconds of work) run three ways, with the same point
function and no files written:
  loop        run_point on each point, one after the other, in this process
  unbatched   each point a Dask task of its own, on an embedded LocalCluster of one worker
              process (one thread) on 127.0.0.1
  batched     the same cluster, the short points sent in batches (what the sweep does)
The overhead per point is (Dask time − loop time) / N, for the points alone: the cluster is
started before the clock starts, the payloads are made before it, and each way is timed
from the first task sent to the last result in (the best of ROUNDS rounds).

    PYTHONPATH=build/python python3 bench/sweep_overhead.py [--points 2000] [--rounds 3]
"""

import argparse
import os
import tempfile
import time

SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=2000)
    ap.add_argument("--rounds", type=int, default=3)
    args = ap.parse_args()

    from distributed import Client, LocalCluster
    from fingergait._sweep import load_spec
    from fingergait._sweep.point import run_point
    from fingergait._sweep.schedule import schedule
    from fingergait._sweep.spec import point_payloads

    n = args.points
    spec = load_spec({
        "task": os.path.join(SOURCE, "scenarios", "tasks", "disk_three_fingers_90.yaml"),
        "what": "fc", "axes": [{"path": "mu", "range": {"from": 0.2, "to": 1.2, "count": n}}]})
    payloads = point_payloads(spec)
    rows = []

    def finished(result):
        rows.append(result)

    best = {}
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address="127.0.0.1:0", scheduler_kwargs={"dashboard": False},
                      local_directory=tempfile.mkdtemp(prefix="fingergait-bench-"),
                      silence_logs=40) as cluster, Client(cluster) as client:
        client.submit(run_point, payloads[0], pure=False).result()  # the worker warm
        run_point(payloads[0])
        for _ in range(args.rounds):
            for way in ("loop", "unbatched", "batched"):
                rows.clear()
                t0 = time.perf_counter()
                if way == "loop":
                    for p in payloads:
                        finished(run_point(p))
                else:
                    schedule(client, payloads, "fc", way == "batched", 1, finished)
                seconds = time.perf_counter() - t0
                assert len(rows) == n
                best[way] = min(best.get(way, seconds), seconds)
    loop = best["loop"]
    print(f"{n} fc points, best of {args.rounds} rounds; load average "
          f"{' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    print(f"{'way':<10} {'total s':>9} {'per point µs':>13} {'overhead µs/point':>18}")
    for way in ("loop", "unbatched", "batched"):
        t = best[way]
        print(f"{way:<10} {t:9.3f} {t / n * 1e6:13.1f} {(t - loop) / n * 1e6:18.1f}")


if __name__ == "__main__":
    main()
