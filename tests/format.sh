#!/usr/bin/env bash
# The C++ sources are as .clang-format lays them out (names the files that are not), and no test
# name hides its case from ctest.
# usage: format.sh SOURCE_DIR
set -euo pipefail
cd "$1"
if [ -d .git ]; then
  mapfile -t files < <(git ls-files --cached --others --exclude-standard '*.cpp' '*.h' |
    while read -r f; do [ -f "$f" ] && echo "$f"; done)
else
  mapfile -t files < <(find . -path './build*' -prune -o \( -name '*.cpp' -o -name '*.h' \) -print)
fi
if ! out=$(clang-format --dry-run -Werror "${files[@]}" 2>&1); then
  bad=$(grep -o '^[^:]*:[0-9]*:[0-9]*: error' <<<"$out" | cut -d: -f1 | sort -u | tr '\n' ' ')
  echo "FAIL: not formatted as .clang-format says (run: clang-format -i $bad)" >&2
  exit 1
fi
# ctest's doctest discovery splits a test name at ';' into two entries that each run nothing (five
# cases ran under no test that way): no ';' in a TEST_CASE name.
if bad=$(grep -n 'TEST_CASE("[^"]*;' "${files[@]}"); then
  echo "FAIL: a ';' in a TEST_CASE name hides the test from ctest: $bad" >&2
  exit 1
fi
