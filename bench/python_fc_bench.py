#!/usr/bin/env python3
"""The overhead of the Python package's fg.fc over the C++ call it makes.

Times, per call, in microseconds (the best of REPEATS timeit repeats of LOOPS calls each):
  fg.fc              the package function (argument conversion, the C++ query, FcResult)
  _fingergait.fc     the extension function alone (pybind11's conversions and the query)
  fg.fc_wrenches     the verdict of a (6, 3) float64 array
and, given --cxx (the built bench/fingergait_bench), the C++ side of each from Google
Benchmark (BM_FcQuery: the same query as fg.fc does it; BM_FcWrenchesQuery: force_closure
of the same six wrenches), and the difference, the cost of crossing into Python.

    PYTHONPATH=build/python python3 bench/python_fc_bench.py --cxx build/bench/fingergait_bench
"""

import argparse
import json
import subprocess
import timeit

import numpy as np

import fingergait as fg
from fingergait import _fingergait as core

SPEC, MU, CONTACTS = "ellipse:4,2.5", 0.3, [0.0, 3.14159, 1.5]


def per_call_us(fn, loops, repeats):
    return min(timeit.repeat(fn, number=loops, repeat=repeats)) / loops * 1e6


def cxx_us(exe, min_time):
    out = subprocess.run(
        [exe, "--benchmark_filter=^BM_(FcQuery|FcWrenchesQuery)$",
         f"--benchmark_min_time={min_time}", "--benchmark_format=json"],
        capture_output=True, text=True, check=True).stdout
    units = {"ns": 1e-3, "us": 1.0, "ms": 1e3}
    return {b["name"]: b["real_time"] * units[b["time_unit"]]
            for b in json.loads(out)["benchmarks"]}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--cxx", help="the built bench/fingergait_bench, for the C++ side")
    parser.add_argument("--loops", type=int, default=20000)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--min-time", type=float, default=0.5)
    args = parser.parse_args()

    r = fg.fc(SPEC, mu=MU, contacts=CONTACTS)
    assert r.force_closure and r.modes == [(1, 2)]
    # The six unit wrenches ±e_i, force-closure (BM_FcWrenchesQuery tests the same).
    wrenches = np.vstack([np.eye(3), -np.eye(3)])
    py = {
        "fg.fc": per_call_us(lambda: fg.fc(SPEC, mu=MU, contacts=CONTACTS), args.loops,
                             args.repeats),
        "_fingergait.fc": per_call_us(lambda: core.fc(SPEC, MU, CONTACTS), args.loops,
                                      args.repeats),
        "fg.fc_wrenches": per_call_us(lambda: fg.fc_wrenches(wrenches), args.loops,
                                      args.repeats),
    }
    for name, us in py.items():
        print(f"{name:16s} {us:8.3f} us per call")
    if args.cxx:
        c = cxx_us(args.cxx, args.min_time)
        q, w = c["BM_FcQuery"], c["BM_FcWrenchesQuery"]
        print(f"{'C++ fc query':16s} {q:8.3f} us per call (BM_FcQuery)")
        print(f"{'C++ fc wrenches':16s} {w:8.3f} us per call (BM_FcWrenchesQuery)")
        print(f"overhead fg.fc          {py['fg.fc'] - q:8.3f} us ({py['fg.fc'] / q:.2f}x)")
        print(f"overhead _fingergait.fc {py['_fingergait.fc'] - q:8.3f} us "
              f"({py['_fingergait.fc'] / q:.2f}x)")
        print(f"overhead fg.fc_wrenches {py['fg.fc_wrenches'] - w:8.3f} us")


if __name__ == "__main__":
    main()
