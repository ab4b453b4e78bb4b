#!/usr/bin/env bash
# The module layout the README's Layout section states, checked:
#   - sim is physics only: its target links neither yaml-cpp nor nlohmann-json (read from the
#     exported link interface of a configured build, BUILD) and no file under sim/ includes
#     either library's headers; the file formats are record/'s.
#   - sim knows no planning task: no file under sim/ names plan's Task, Goal or PlannerSettings
#     (plan/task.h), nor includes a plan header.
#   - render is GL only, over core: its target links neither fingergait::sim nor
#     fingergait::record (the exported link interface again) and no file under render/ includes
#     their headers; what is drawn from runs is figures/'s.
#   - mjcf writes text only: its target links no MuJoCo (nor a file-format library) and no
#     file under mjcf/ includes MuJoCo's headers; tests/mujoco/ replays its exports.
#   - where the phase variant (sim/scenario.h: Phase) is dispatched: the sites per module,
#     printed so that the README's count can be compared with the code (with --sites, each
#     site's line).
#   - tests/ mirrors the library: every source of the library modules has its test file.
#
#   scripts/check_layout.sh [BUILD]     # BUILD: default build-ci
set -euo pipefail
cd "$(dirname "$0")/.."
show_sites=0
if [[ ${1:-} == --sites ]]; then
  show_sites=1
  shift
fi
build=${1:-build-ci}
fail=0

export_file=$(find "$build/CMakeFiles/Export" -name fingergaitTargets.cmake -print -quit 2>/dev/null || true)
if [[ -z $export_file ]]; then
  echo "check_layout: no fingergaitTargets.cmake under $build/CMakeFiles/Export (configure $build first)" >&2
  exit 2
fi
# A module that must not depend on others: its exported link interface (the
# INTERFACE_LINK_LIBRARIES line of its set_target_properties block) matches none of
# `links` and no file under MODULE/ matches `includes` (grep -E patterns).
#   forbid MODULE WHAT LINKS INCLUDES
forbid() {
  local module=$1 what=$2 links=$3 includes=$4 line hits
  line=$(awk "/set_target_properties\\(fingergait::$module /{s=1} s&&/INTERFACE_LINK_LIBRARIES/{print; exit}" \
           "$export_file")
  if [[ -z $line ]]; then
    echo "check_layout: fingergait::$module's link interface not found in $export_file" >&2
    exit 1
  fi
  if grep -q -E "$links" <<<"$line"; then
    echo "check_layout: fingergait::$module links $what: $line" >&2
    fail=1
  fi
  if hits=$(git grep -n -E "$includes" -- "$module/"); then
    echo "check_layout: $module/ includes $what's headers:" >&2
    echo "$hits" >&2
    fail=1
  fi
}
# sim is physics only; render is GL only, over core.
forbid sim "a file-format library" 'yaml-cpp|nlohmann' '#include <(yaml-cpp|nlohmann)/'
# sim knows no planning task (plan/task.h: Task, Goal, PlannerSettings).
if hits=$(git grep -n -E '\b(struct|class) (Task|Goal|PlannerSettings)\b|\b(plan::)?(Task|PlannerSettings)\b[ &]|#include "fingergait/plan/' -- sim/); then
  echo "check_layout: sim/ names a planning task (plan/task.h's):" >&2
  echo "$hits" >&2
  fail=1
fi
forbid render "sim or record" 'fingergait::(sim|record)' '#include "fingergait/(sim|record)/'
forbid mjcf "MuJoCo or a file-format library" 'mujoco|yaml-cpp|nlohmann' '#include <(mujoco|yaml-cpp|nlohmann)/'

# A site: a line that visits the phase variant (std::visit) or asks for one of its kinds by
# type (get_if, holds_alternative, get of RollPhase, GaitPhase, SlidePhase, or a template's P).
# PhaseKind, the kind of a row or a record, is a plain enum and is not counted.
sites_re='std::visit|(get_if|holds_alternative|get)<(sim::)?(RollPhase|GaitPhase|SlidePhase|P)>'
# The sites under the given paths, comment lines left out.
sites() { (git grep -n -E "$sites_re" -- "$@" || true) | grep -v -E '^[^:]*:[0-9]+: *//' || true; }
printf 'check_layout: phase-variant dispatch sites (lines) per module:'
for module in core contact sim record mjcf plan render figures cli python; do
  n=$(sites "$module/" | wc -l)
  printf ' %s %s' "$module" "$n"
done
printf '\n'
if [[ $show_sites -eq 1 ]]; then
  sites core contact sim record mjcf plan render figures cli python
fi
# tests/ mirrors the library: each source MODULE/src/[DIR/]NAME.cpp of the library modules has
# its test file tests/MODULE/NAME_test.cpp, but for these (the reason beside each):
#   render/src/gl_functions.cpp  loads the GL entry points: it needs a context of its own on
#                                the test's thread, and every GL test goes through it
# (cli/ is tested through the program, tests/cli/; python/src through pytest, tests/python/.)
untested_ok="render/src/gl_functions.cpp"
untested=()
for src in $(git ls-files -- '*/src/*.cpp' '*/src/**/*.cpp'); do
  module=${src%%/*}
  case $module in core | contact | sim | record | mjcf | plan | render | figures) ;; *) continue ;; esac
  [[ " $untested_ok " == *" $src "* ]] && continue
  name=$(basename "$src" .cpp)
  [[ -f tests/$module/${name}_test.cpp ]] || untested+=("$src")
done
if [[ ${#untested[@]} -gt 0 ]]; then
  echo "check_layout: library sources without their test file tests/MODULE/NAME_test.cpp: ${untested[*]}" >&2
  fail=1
fi

[[ $fail -eq 0 ]] && echo "check_layout: sim links neither yaml-cpp nor nlohmann-json" \
  "and knows no planning task;" \
  "render links neither sim nor record; mjcf links no MuJoCo;" \
  "every library source has its test file"
exit $fail
