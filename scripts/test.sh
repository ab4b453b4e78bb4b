#!/usr/bin/env bash
# The whole test suite: a warnings-as-errors Release build and an address + undefined
# behaviour sanitizer build, each running every ctest test.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
jobs=$(nproc)

cmake -S . -B build-ci -DCMAKE_BUILD_TYPE=Release -DFINGERGAIT_WERROR=ON >/dev/null
cmake --build build-ci -j"$jobs"
ctest --test-dir build-ci --output-on-failure -j"$jobs"

cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFINGERGAIT_WERROR=ON \
      -DFINGERGAIT_SANITIZE=ON -DFINGERGAIT_BUILD_BENCH=OFF >/dev/null
cmake --build build-asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j"$jobs"
echo "test.sh: all tests passed (Release -Werror and ASan/UBSan)"
