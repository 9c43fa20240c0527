#!/usr/bin/env bash
# The fap subcommands run as a user would: help, info, check (good and bad files), convert both ways.
# usage: fap.sh TOONFACE SAMPLES_DIR
set -euo pipefail
toonface=$1
samples=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$toonface" --help | grep >/dev/null '^  fap ' || fail "--help lists fap"
# every benchmark is in bench --help (they were added without it once)
"$toonface" bench --help >"$work/bench_help"
for verb in fap deform dialog render speech chat; do
  grep >/dev/null "toonface bench $verb" "$work/bench_help" || fail "bench --help lacks $verb"
done
"$toonface" fap --help | grep >/dev/null 'fap info FILE' || fail "fap --help"
"$toonface" fap info --help | grep >/dev/null 'fap convert' || fail "fap info --help"

"$toonface" fap info "$samples/xface_test.fap" >"$work/info"
grep -q '^frames:    43$' "$work/info" || fail "info frames"
grep -q '^duration:  1.720 s$' "$work/info" || fail "info duration"
grep -q '^FAPs used: 48 low-level$' "$work/info" || fail "info FAPs used"
grep -q ' open_jaw .*MNS' "$work/info" || fail "info lists open_jaw"
"$toonface" fap info "$samples/greta_1-Welcome_1.fap" | grep >/dev/null '^visemes:   none$' || fail "greta visemes"

"$toonface" fap check "$samples/xface_test.fap" "$samples/xface_joy.fap" | grep -c ': ok' | grep >/dev/null 2 ||
  fail "check ok"
printf '2.1 x 25 1\n0 0 1\n' >"$work/bad.fap"
set +e
out=$("$toonface" fap check "$samples/xface_test.fap" "$work/bad.fap")
rc=$?
set -e
[ $rc -eq 1 ] || fail "check exits 1 on a bad file (got $rc)"
echo "$out" | grep >/dev/null "^$work/bad.fap:2:6: mask of frame 0: expected 68 flags, found 3$" ||
  fail "check names file:line:column: $out"

"$toonface" fap convert "$samples/xface_joy.fap" "$work/joy.expr" >/dev/null
[ "$(grep -vc '^#' "$work/joy.expr")" -eq 108 ] || fail "one line per frame"
"$toonface" fap convert "$work/joy.expr" "$work/joy.fap" --fps 25 >/dev/null
"$toonface" fap convert "$work/joy.fap" "$work/joy2.expr" >/dev/null
cmp -s "$work/joy.expr" "$work/joy2.expr" || fail ".expr → .fap → .expr changes values"

set +e
"$toonface" fap convert "$samples/xface_joy.fap" "$work/x.txt" 2>"$work/err"; rc=$?
"$toonface" fap nonsense 2>/dev/null; rc2=$?
"$toonface" fap info 2>/dev/null; rc3=$?
set -e
[ $rc -eq 2 ] && grep -q 'unknown format' "$work/err" || fail "convert refuses an unknown extension"
[ $rc2 -eq 2 ] && [ $rc3 -eq 2 ] || fail "bad usage exits 2"
"$toonface" fap table | grep >/dev/null '^68  pull_r_ear' || fail "table"
echo "cli fap: all passed"
