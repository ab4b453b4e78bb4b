#!/usr/bin/env bash
# Re-bless golden trajectories on purpose: run each scenario of tests/golden/goldens.txt
# (or only the NAMEs given) twice with the built fingergait, refuse a run that fails or is
# not byte-identical the second time, show how it differs from the old golden, copy its
# trajectory.csv to tests/golden/NAME.csv, and print `git status` and `git diff --stat` of
# tests/golden.
#
#   scripts/bless_goldens.sh                   # every golden
#   scripts/bless_goldens.sh circle_roll       # scenarios/circle_roll.yaml only
#   FINGERGAIT_BUILD=build-ci scripts/bless_goldens.sh   # another build directory
#
# The build directory (default: build) must be configured; fingergait is rebuilt first.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${FINGERGAIT_BUILD:-build}
exe="$build/cli/fingergait"
list=tests/golden/goldens.txt

cmake --build "$build" --target fingergait >/dev/null
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The scenarios of the list: '#' comments and blank lines dropped.
mapfile -t scenarios < <(sed -e 's/#.*//' -e 's/^[[:space:]]*//' -e 's/[[:space:]]*$//' \
                             -e '/^$/d' "$list")
declare -A listed=()
for scenario in "${scenarios[@]}"; do listed[$(basename "$scenario" .yaml)]=1; done
for name in "$@"; do
  if [[ -z ${listed[$name]:-} ]]; then
    echo "bless_goldens: $name is not in $list (add scenarios/$name.yaml there first)" >&2
    exit 2
  fi
done

blessed=0
for scenario in "${scenarios[@]}"; do
  name=$(basename "$scenario" .yaml)
  if (($# > 0)) && [[ ! " $* " == *" $name "* ]]; then continue; fi
  golden=tests/golden/$name.csv
  for run in 1 2; do
    "$exe" run "$scenario" --out "$tmp/$name/$run" --no-frames >/dev/null
  done
  if ! cmp -s "$tmp/$name/1/trajectory.csv" "$tmp/$name/2/trajectory.csv"; then
    echo "bless_goldens: $scenario is not deterministic (two runs differ); nothing blessed" >&2
    exit 1
  fi
  if [[ -f $golden ]]; then
    echo "$name: old golden vs new run: $("$exe" compare "$golden" "$tmp/$name/1/trajectory.csv" || true)"
  else
    echo "$name: new golden"
  fi
  cp "$tmp/$name/1/trajectory.csv" "$golden"
  blessed=$((blessed + 1))
done

echo "blessed $blessed golden(s). Review the change before committing:"
git status --short -- tests/golden
git diff --stat -- tests/golden
echo "and say in the commit message why each golden changed."
