#!/usr/bin/env bash
# The installed package, checked the way another project uses it: installs a configured and
# built fingergait build directory into a fresh prefix inside it, builds tests/consumer
# against that prefix alone (find_package(fingergait) through CMAKE_PREFIX_PATH) and runs it
# on scenarios/circle_roll.yaml. Also checks that no installed file names the source or build
# tree, that installed headers include only installed headers, and that the installed
# program runs.
#
#   scripts/check_package.sh [BUILD]     # BUILD: default build-ci
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(realpath "${1:-build-ci}")
work=$build/package
prefix=$work/prefix
consumer=$work/consumer

rm -rf "$work"
cmake --install "$build" --prefix "$prefix" >/dev/null
cmake_dir=$prefix/lib/cmake/fingergait
for f in fingergaitConfig.cmake fingergaitConfigVersion.cmake fingergaitTargets.cmake; do
  [[ -f $cmake_dir/$f ]] || { echo "check_package: $cmake_dir/$f not installed" >&2; exit 1; }
done
# The prefix lives inside the build tree, so an absolute path into it would leak too.
if leaks=$(grep -rlF -e "$PWD" -e "$build" "$cmake_dir" "$prefix/include"); then
  echo "check_package: installed files name the source or build tree:" >&2
  echo "$leaks" >&2
  exit 1
fi

# Every header an installed header includes by a quoted path is installed too (none reaches
# into a module's src/).
while read -r header included; do
  if [[ ! -f $prefix/include/$included ]]; then
    echo "check_package: ${header#"$prefix"/} includes $included, which is not installed" >&2
    exit 1
  fi
done < <(grep -rHo '^#include "[^"]*"' "$prefix/include" | sed 's/:#include "\(.*\)"$/ \1/')

cmake -S tests/consumer -B "$consumer" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >/dev/null
found=$(sed -n 's/^fingergait_DIR:PATH=//p' "$consumer/CMakeCache.txt")
if [[ $found != "$cmake_dir" ]]; then
  echo "check_package: the consumer found fingergait in '$found', not in $cmake_dir" >&2
  exit 1
fi
cmake --build "$consumer" -j"$(nproc)" >/dev/null
"$consumer/fingergait_consumer" scenarios/circle_roll.yaml "$consumer/out"
"$prefix/bin/fingergait" fc --object ellipse:4,2.5 --mu 0.3 --contacts 0,3.14159,1.5 --json \
  >/dev/null
# The Python package, when the build has it: imported from the prefix alone, and working.
site=$(sed -n 's/^FINGERGAIT_PYTHON_INSTALL_DIR:[A-Z]*=//p' "$build/CMakeCache.txt")
python=$(sed -n 's/^Python3_EXECUTABLE:[A-Z]*=//p' "$build/CMakeCache.txt")
if [[ -n $site && $(sed -n 's/^FINGERGAIT_BUILD_PYTHON:BOOL=//p' "$build/CMakeCache.txt") == ON ]]; then
  (cd "$work" && PYTHONPATH="$prefix/$site" PYTHONDONTWRITEBYTECODE=1 "$python" -c '
import sys, fingergait as fg
assert fg.__file__.startswith(sys.argv[1]), fg.__file__
assert fg.fc("ellipse:4,2.5", mu=0.3, contacts=[0.0, 3.14159, 1.5]).modes == [(1, 2)]
import importlib  # every module of the sweep, installed beside the package
for m in ("spec", "paths", "yaml_io", "point", "schedule", "cluster", "store", "results", "figure", "interrupt",
          "runner", "command"):
    importlib.import_module("fingergait._sweep." + m)
' "$prefix/")
  echo "check_package: the Python package installed in $prefix/$site imports and runs"
fi
echo "check_package: the package installed in $prefix builds and runs tests/consumer"
