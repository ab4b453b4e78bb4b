#!/usr/bin/env bash
# The whole test suite: the formatting check (.clang-format), a warnings-as-errors Release
# build (-O2) and an address + undefined behaviour sanitizer build, each running every
# ctest test; the installed package checked
# with tests/consumer; and an -O0 build held to the determinism hashes of the -O2 build.
set -euo pipefail
cd "$(dirname "$0")/.."
# ccache (CMakeLists.txt) shares its cache between clones at different paths: paths under the
# clone are hashed and compiled relative to it, and the working directory of the -g builds is
# not hashed (the debug info, and so a sanitizer report's file names, may then name the clone
# that compiled first). __FILE__ is relative to the build directory, which FINGERGAIT_DEMAND's
# messages strip (core/src/error.cpp). Test sources that hold the clone's path
# (FINGERGAIT_SOURCE_DIR, FINGERGAIT_EXE) are compiled again in each clone.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-true}"
scripts/install_deps.sh
scripts/check_format.sh
jobs=$(nproc)

cmake -S . -B build-ci -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" \
      -DFINGERGAIT_WERROR=ON >/dev/null
cmake --build build-ci -j"$jobs"
ctest --test-dir build-ci --output-on-failure -j"$jobs"
scripts/check_package.sh build-ci
scripts/check_layout.sh build-ci

# The determinism contract at -O0: only the program, against the hashes the -O2 build met.
cmake -S . -B build-O0 -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O0 \
      -DFINGERGAIT_WERROR=ON -DFINGERGAIT_BUILD_BENCH=OFF >/dev/null
cmake --build build-O0 -j"$jobs" --target fingergait
ctest --test-dir build-O0 --output-on-failure -R '^determinism_hashes$'

# The sanitizer build at -O1 with line tables only (-g1: enough for a report's stack, which is
# what the sanitizers print): RelWithDebInfo's -O2 -g took twice the CPU to compile (2402 s
# against 1238 s, cold, with ccache off) for tests that took the same CPU (493 s against 492 s).
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
      -DFINGERGAIT_WERROR=ON -DFINGERGAIT_SANITIZE=ON -DFINGERGAIT_BUILD_BENCH=OFF >/dev/null
cmake --build build-asan -j"$jobs"
# A test that fails is run once more: LeakSanitizer's own tracer now and then crashes at a
# program's exit ("Tracer caught signal 11", no leak found), which says nothing of the code;
# a failure of the code fails twice.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" --repeat until-pass:2
# The libFuzzer targets, briefly: every seed once, then 10 s each (tests/fuzz/README.md).
scripts/fuzz.sh 10
echo "test.sh: all tests passed (Release -O2 -Werror with the Python suite, the installed package," \
     "-O0 determinism, ASan/UBSan, fuzzing)"
