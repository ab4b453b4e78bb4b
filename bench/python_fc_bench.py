#!/usr/bin/env python3
"""The overhead of the Python package's fg.fc over the C++ call it makes.

Times, per call, in microseconds (the best of REPEATS timeit repeats of LOOPS calls each,
over ROUNDS rounds that alternate with the C++ benchmark):
  fg.fc              the package function (argument conversion, the C++ query, FcResult)
  _fingergait.fc     the extension function alone (pybind11's conversions and the query)
  fg.fc_wrenches     the verdict of a (6, 3) float64 array
and, given --cxx (the built bench/fingergait_bench), the C++ side of each from Google
Benchmark (BM_FcQuery: the same query as fg.fc does it; BM_FcWrenchesQuery: force_closure
of the same six wrenches; the best of REPEATS repetitions of MIN_TIME s each), and the
difference, the cost of crossing into Python.

    PYTHONPATH=build/python python3 bench/python_fc_bench.py --cxx build/bench/fingergait_bench
"""

import argparse
import json
import math
import subprocess
import timeit

import numpy as np

import fingergait as fg
from fingergait import _fingergait as core

SPEC, MU, CONTACTS = "ellipse:4,2.5", 0.3, [0.0, 3.14159, 1.5]


def per_call_us(fn, loops, repeats):
    return min(timeit.repeat(fn, number=loops, repeat=repeats)) / loops * 1e6


def cxx_us(exe, min_time, repeats):
    """The best of `repeats` Google Benchmark repetitions of each C++ query, in µs."""
    out = subprocess.run(
        [exe, "--benchmark_filter=^BM_(FcQuery|FcWrenchesQuery)$",
         f"--benchmark_min_time={min_time}", f"--benchmark_repetitions={repeats}",
         "--benchmark_format=json"],
        capture_output=True, text=True, check=True).stdout
    units = {"ns": 1e-3, "us": 1.0, "ms": 1e3}
    best = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("run_type") == "aggregate":
            continue
        us = b["real_time"] * units[b["time_unit"]]
        best[b["run_name"]] = min(us, best.get(b["run_name"], us))
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--cxx", help="the built bench/fingergait_bench, for the C++ side")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--loops", type=int, default=2000)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--min-time", type=float, default=0.2)
    args = parser.parse_args()

    r = fg.fc(SPEC, mu=MU, contacts=CONTACTS)
    assert r.force_closure and r.modes == [(1, 2)]
    # The six unit wrenches ±e_i, force-closure (BM_FcWrenchesQuery tests the same).
    wrenches = np.vstack([np.eye(3), -np.eye(3)])
    calls = {
        "fg.fc": lambda: fg.fc(SPEC, mu=MU, contacts=CONTACTS),
        "_fingergait.fc": lambda: core.fc(SPEC, MU, CONTACTS),
        "fg.fc_wrenches": lambda: fg.fc_wrenches(wrenches),
    }
    # ROUNDS rounds of Python then C++, the best of each side over all of them, so that a
    # burst of load on a shared machine does not land on one side only.
    py, c = {}, {}
    for _ in range(args.rounds):
        for name, fn in calls.items():
            py[name] = min(py.get(name, math.inf), per_call_us(fn, args.loops, args.repeats))
        if args.cxx:
            for name, us in cxx_us(args.cxx, args.min_time, args.repeats).items():
                c[name] = min(c.get(name, math.inf), us)
    for name, us in py.items():
        print(f"{name:16s} {us:8.3f} us per call")
    if c:
        q, w = c["BM_FcQuery"], c["BM_FcWrenchesQuery"]
        print(f"{'C++ fc query':16s} {q:8.3f} us per call (BM_FcQuery)")
        print(f"{'C++ fc wrenches':16s} {w:8.3f} us per call (BM_FcWrenchesQuery)")
        print(f"overhead fg.fc          {py['fg.fc'] - q:8.3f} us ({py['fg.fc'] / q:.2f}x)")
        print(f"overhead _fingergait.fc {py['_fingergait.fc'] - q:8.3f} us "
              f"({py['_fingergait.fc'] / q:.2f}x)")
        print(f"overhead fg.fc_wrenches {py['fg.fc_wrenches'] - w:8.3f} us")


if __name__ == "__main__":
    main()
