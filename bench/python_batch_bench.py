#!/usr/bin/env python3
"""Batch queries from Python (issue 23): grasps per second of fg.fc_batch and
fg.mu_critical_batch on 1 and 2 threads, against fg.fc one call at a time.

N random grasps of 3 contacts (uniform in [0, 2 pi), seed 23) on the ellipse (4, 2.5) at
mu = 0.3, the object a Shape parsed once. Each figure is the best (and the median) over
ROUNDS rounds of one timed call of the whole batch, the thread counts alternating within a
round so that a burst of load on a shared machine does not land on one of them only:
  fg.fc_batch          threads=1 and threads=2 (the issue's target: >= 2 M grasps/s on two)
  fg.mu_critical_batch threads=1 and threads=2, on N // 5 of the rows
  fg.fc                one call a grasp, with the SPEC string and with the Shape (the best of
                       REPEATS timeit repeats of LOOPS calls)
and the CPU time a grasp (the process's, all threads; the median over the rounds): on a
machine whose other work leaves a thread no core, threads=2 gains no wall time, and the CPU
time tells what a grasp costs on a core of its own.
The results are checked first: fc_batch's rows equal fg.fc's on a sample, and threads=1 and 2
give identical arrays.

    PYTHONPATH=build/python python3 bench/python_batch_bench.py
"""

import argparse
import os
import statistics
import time
import timeit

import numpy as np

import fingergait as fg

SPEC, MU, N_CONTACTS = "ellipse:4,2.5", 0.3, 3


def timed(fn, cpu):
    """The wall seconds of fn(); its CPU seconds (all threads of the process) appended to cpu."""
    t, c = time.perf_counter(), time.process_time()
    fn()
    cpu.append(time.process_time() - c)
    return time.perf_counter() - t


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--rows", type=int, default=1_000_000)
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--loops", type=int, default=2000)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()

    shape = fg.Shape(SPEC)
    u = np.random.default_rng(23).uniform(0, 2 * np.pi, size=(args.rows, N_CONTACTS))
    few = u[: args.rows // 5]

    one, two = fg.fc_batch(shape, MU, u, threads=1), fg.fc_batch(shape, MU, u, threads=2)
    assert all(a.tobytes() == b.tobytes() for a, b in zip(one, two))
    for i in range(0, args.rows, max(1, args.rows // 200)):
        assert fg.fc(shape, MU, u[i]) == (one.force_closure[i], one.modes_of(i), one.epsilon[i])

    load = os.getloadavg()
    batch = {("fc_batch", t): [] for t in (1, 2)}
    batch.update({("mu_critical_batch", t): [] for t in (1, 2)})
    cpu = {key: [] for key in batch}
    for _ in range(args.rounds):
        for threads in (1, 2):
            key = ("fc_batch", threads)
            batch[key].append(args.rows / timed(
                lambda: fg.fc_batch(shape, MU, u, threads=threads), cpu[key]))
            key = ("mu_critical_batch", threads)
            batch[key].append(len(few) / timed(
                lambda: fg.mu_critical_batch(shape, few, threads=threads), cpu[key]))
    c = list(u[0])
    per_call = {
        "fg.fc (SPEC)": lambda: fg.fc(SPEC, MU, c),
        "fg.fc (Shape)": lambda: fg.fc(shape, MU, c),
    }
    us = {name: min(timeit.repeat(fn, number=args.loops, repeat=args.repeats)) / args.loops * 1e6
          for name, fn in per_call.items()}
    load_after = os.getloadavg()

    print(f"{args.rows} grasps of {N_CONTACTS} contacts on {SPEC}, mu = {MU}; "
          f"force-closure: {one.force_closure.mean():.3f}; modes width k = {one.modes.shape[1]}")
    print(f"load average {load[0]:.2f} before, {load_after[0]:.2f} after; "
          f"{os.cpu_count()} hardware threads")
    for (name, threads), rates in batch.items():
        rows = args.rows if name == "fc_batch" else len(few)
        cpu_ns = statistics.median(cpu[name, threads]) / rows * 1e9
        print(f"{name:18s} threads={threads}  best {max(rates) / 1e6:6.3f} M grasps/s  "
              f"median {statistics.median(rates) / 1e6:6.3f} M/s  "
              f"({1e9 / max(rates):7.1f} ns wall, {cpu_ns:7.1f} ns CPU a grasp)")
    for name, t in us.items():
        print(f"{name:18s} {t:9.3f} us a call ({1 / t:6.3f} M grasps/s)")
    best2 = max(batch["fc_batch", 2])
    print(f"target fc_batch >= 2 M grasps/s on two threads: {best2 / 1e6:.3f} M/s, "
          f"{'met' if best2 >= 2e6 else 'NOT met'}")


if __name__ == "__main__":
    main()
