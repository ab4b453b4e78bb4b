#!/usr/bin/env bash
# Builds the benchmark in Release, runs it, times the two whole atlas commands, and prints
# the ratios against the qhull and GLPK peers. Usage, from anywhere:
#   bench/run.sh                    # build dir build-bench, --benchmark_min_time=0.2
#   BUILD_DIR=b MIN_TIME=1 RUNS=20 bench/run.sh
# Needs cmake, a C++20 compiler, the packages of scripts/install_deps.sh, and python3 (for
# the ratio table).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
build="${BUILD_DIR:-build-bench}"
min_time="${MIN_TIME:-0.2}"
runs="${RUNS:-10}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

echo "== machine"
echo "nproc: $(nproc)"
echo "cpu:   $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
echo "os:    $( (. /etc/os-release && echo "$PRETTY_NAME") 2>/dev/null || uname -s), kernel $(uname -r)"
echo "load:  $(uptime)"

echo "== build (Release, $build)"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DFINGERGAIT_BUILD_TESTS=ON \
      -DFINGERGAIT_BUILD_BENCH=ON >/dev/null
cmake --build "$build" --target fingergait fingergait_bench fingergait_sim_bench \
      fingergait_gait_path_bench -j"$(nproc)"
bench_exe="$build/bench/fingergait_bench"
cli_exe="$build/cli/fingergait"

echo "== benchmark (--benchmark_min_time=$min_time)"
"$bench_exe" --benchmark_min_time="$min_time" --benchmark_format=console \
             --benchmark_out="$work/bench.json" --benchmark_out_format=json

echo "== ratios (tests per second, method / peer)"
python3 - "$work/bench.json" <<'PY'
import json, re, sys
rate = {}
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    m = re.fullmatch(r"BM_ForceClosure<(\w+)>/n:(\d+)", b["name"])
    if m:
        rate[(m[1], int(m[2]))] = b["items_per_second"]
ns = sorted({n for _, n in rate})
print(f"{'method':10} {'n':>3} {'tests/s':>12} {'/ qhull':>9} {'/ GLPK':>9}")
for method in ("Dispatch", "Def31", "Fast"):
    for n in ns:
        r = rate[(method, n)]
        print(f"{method:10} {n:3d} {r:12.4g} {r / rate[('Qhull', n)]:8.1f}x {r / rate[('Glpk', n)]:8.1f}x")
r3 = rate[("Dispatch", 3)] / rate[("Qhull", 3)]
print(f"target n = 3, force_closure >= 100x qhull: {r3:.1f}x -> {'met' if r3 >= 100 else 'MISSED'}")
PY

# Wall time of one whole command (process start, sweep, file writing) in seconds.
wall() {
  local t0 t1
  t0=$(date +%s.%N)
  "$@" >/dev/null 2>&1
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.6f\n", b - a }'
}

# Best and median of $runs runs, after one untimed run that warms the page cache.
time_command() {
  local out="$work/atlas" times
  "$@" --out "$out" >/dev/null 2>&1
  times=$(for _ in $(seq "$runs"); do rm -rf "$out"; wall "$@" --out "$out"; done | sort -g)
  python3 - "$*" $times <<'PY'
import statistics, sys
cmd, t = sys.argv[1], [float(x) for x in sys.argv[2:]]
print(f"{cmd}\n  best {min(t):.3f} s, median {statistics.median(t):.3f} s over {len(t)} runs"
      f" -> target < 0.5 s {'met' if statistics.median(t) < 0.5 else 'MISSED'} (median)")
PY
}

echo "== whole commands (wall time, $runs runs)"
time_command "$cli_exe" atlas --object ellipse:4,2.5 --mu 0.3 --fingers 3 --res 256
time_command "$cli_exe" atlas --object ellipse:4,2.5 --mu 0.3 --fingers 2 --res 2048
time_command "$cli_exe" run scenarios/ellipse_rotate_120.yaml --no-frames

echo "== simulation (--benchmark_min_time=$min_time)"
"$build/bench/fingergait_sim_bench" --benchmark_min_time="$min_time"
echo "load after: $(uptime)"
echo "== gait transfers (--benchmark_min_time=$min_time)"
"$build/bench/fingergait_gait_path_bench" --benchmark_min_time="$min_time"
