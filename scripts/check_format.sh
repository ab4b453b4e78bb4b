#!/usr/bin/env bash
# Every C++ source and header of the project is formatted as .clang-format says (clang-format
# from Debian's clang-format package). Fix with:
#   git ls-files '*.cpp' '*.h' | grep -v '^tests/bad/inputs/\|^tests/fuzz/corpus/' | xargs clang-format -i
set -euo pipefail
cd "$(dirname "$0")/.."
files=$(git ls-files '*.cpp' '*.h' | grep -v '^tests/bad/inputs/\|^tests/fuzz/corpus/')
if ! clang-format --dry-run --Werror $files 2>/tmp/check_format.$$; then
  echo "check_format: these files are not formatted (.clang-format):" >&2
  grep -o '^[^:]*:' /tmp/check_format.$$ | sort -u | sed 's/:$//' >&2
  rm -f /tmp/check_format.$$
  exit 1
fi
rm -f /tmp/check_format.$$
echo "check_format: $(echo "$files" | wc -l) files formatted"
