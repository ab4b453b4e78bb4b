#!/usr/bin/env python3
"""Are this machine's cores the sweep's? (issue 23, bench/README.md's 17-point sweep).

The points of a sweep file run one after the other, without Dask, in one process, then in
PROCESSES processes at once (each running them all). Where the cores are free and
independent, every process takes as long as the one alone; where other work or the host
shares them, the processes run slower together, and a sweep on as many workers as cores
cannot be that many times faster than one worker.

    PYTHONPATH=build/python python3 bench/sweep_cores_check.py [SWEEP.yaml] [--processes 2]
"""

import argparse
import multiprocessing
import os
import time

SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run_all(path):
    """Every point of the sweep file, in this process: (wall s, CPU s)."""
    from fingergait._sweep import load_spec
    from fingergait._sweep.point import run_point
    from fingergait._sweep.spec import point_payloads
    points = point_payloads(load_spec(path))
    wall, cpu = time.perf_counter(), time.process_time()
    for p in points:
        run_point(p)
    return time.perf_counter() - wall, time.process_time() - cpu


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweep", nargs="?",
                    default=os.path.join(SOURCE, "scenarios/sweeps/ellipse_clockwise_mu.yaml"))
    ap.add_argument("--processes", type=int, default=os.cpu_count() or 2)
    args = ap.parse_args()
    # Fresh processes, each importing the package itself, as spawned Dask workers do.
    ctx = multiprocessing.get_context("spawn")
    with ctx.Pool(1) as pool:
        alone = pool.apply(run_all, (args.sweep,))
    with ctx.Pool(args.processes) as pool:
        together = pool.map(run_all, [args.sweep] * args.processes)
    print(f"alone: {alone[0]:.3f} s wall, {alone[1]:.3f} s CPU")
    for k, (wall, cpu) in enumerate(together):
        print(f"{args.processes} at once, process {k}: {wall:.3f} s wall, {cpu:.3f} s CPU "
              f"({wall / alone[0]:.2f} of alone)")


if __name__ == "__main__":
    main()
