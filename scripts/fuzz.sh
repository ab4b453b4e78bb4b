#!/usr/bin/env bash
# The libFuzzer targets of tests/fuzz: builds them with clang in build-fuzz
# (FINGERGAIT_FUZZ: ASan + UBSan + coverage), runs each once over its committed seed
# corpus (the regressions), then fuzzes each for SECONDS (default 10) starting from the
# seeds. A target's seeds are its committed corpus, tests/fuzz/corpus/TARGET, and the
# refused inputs of tests/bad/inputs it reads (scenario: *.yaml, points: *.txt, wrenches:
# *.w; the empty file for all three), gathered into build-fuzz/seeds/TARGET. Fails on any
# crash, leak, timeout or undefined behaviour; the input that caused it is left in
# build-fuzz/artifacts/. New inputs go to build-fuzz/corpus/, never into the committed
# seeds. tests/fuzz/README.md has the longer command.
#
#   scripts/fuzz.sh [SECONDS_PER_TARGET]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-10}
jobs=$(nproc)
build=build-fuzz
targets=(scenario points wrenches force_closure)
# The inputs of tests/bad/inputs each target reads.
declare -A bad_inputs=([scenario]="*.yaml empty.txt" [points]="*.txt" [wrenches]="*.w empty.txt"
                       [force_closure]="")

# -O1 with line tables (-g1), as libFuzzer's documentation builds its targets and as
# scripts/test.sh builds the sanitizer build: -O2 -g compiles for twice as long.
cmake -S . -B "$build" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFINGERGAIT_FUZZ=ON \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
      -DFINGERGAIT_BUILD_TESTS=OFF -DFINGERGAIT_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" --target fuzz -j"$jobs"

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
mkdir -p "$build/artifacts"
summary=()
for t in "${targets[@]}"; do
  exe="$build/tests/fuzz/fuzz_$t"
  seeds="$build/seeds/$t"
  rm -rf "$seeds"
  mkdir -p "$seeds"
  cp tests/fuzz/corpus/"$t"/* "$seeds"/
  read -ra patterns <<<"${bad_inputs[$t]}"
  for pattern in "${patterns[@]}"; do
    cp tests/bad/inputs/$pattern "$seeds"/
  done
  work="$build/corpus/$t"
  mkdir -p "$work"
  log="$build/fuzz_$t.log"
  dict=()
  [[ -f "tests/fuzz/$t.dict" ]] && dict=(-dict="tests/fuzz/$t.dict")
  # Every seed once: the regression inputs of earlier findings among them.
  "$exe" -runs=0 -timeout=30 -rss_limit_mb=2048 -artifact_prefix="$build/artifacts/$t-" \
    "$seeds" >"$log" 2>&1 || { cat "$log"; echo "fuzz.sh: fuzz_$t fails on its seed corpus" >&2; exit 1; }
  # Then fuzzing for the given time, from the seeds and what earlier runs found.
  "$exe" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=2048 -max_len=65536 "${dict[@]}" \
    -print_final_stats=1 -artifact_prefix="$build/artifacts/$t-" "$work" "$seeds" \
    >>"$log" 2>&1 || { tail -n 60 "$log"; echo "fuzz.sh: fuzz_$t found a failure (input in $build/artifacts/)" >&2; exit 1; }
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  summary+=("fuzz_$t: $(ls "$seeds" | wc -l) seeds, ${runs:-?} runs in ${seconds} s")
done
printf '%s\n' "${summary[@]}"
echo "fuzz.sh: no crash, leak, timeout or undefined behaviour in ${#targets[@]} targets"
