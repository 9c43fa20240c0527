#!/usr/bin/env bash
# Every command's --help is accurate: each option the code of a command takes is named in its
# help, and each option its help names is taken (not refused as unknown).
# usage: help.sh TOONFACE CHECKOUT
# SPDX-License-Identifier: GPL-3.0-or-later
set -euo pipefail
toonface=$1
src=$2/tools/toonface
fail() { echo "FAIL: $*" >&2; exit 1; }

commands=$("$toonface" --help | awk '/^commands:/ {on = 1; next} on && /^  [a-z]/ {print $1}')
[ "$(wc -w <<<"$commands")" -ge 12 ] || fail "toonface --help lists $(wc -w <<<"$commands") commands"
"$toonface" --help | grep >/dev/null -- '--quiet' || fail "toonface --help names the options every command takes"
[ "$("$toonface" -V)" = "$("$toonface" --version)" ] || fail "-V is --version"

# The options a source file takes.
options_in() {
  grep -ohE '(option|flag|number|integer)\("--[a-z-]+"' "$@" | grep -oE -- '--[a-z-]+' | sort -u
}
for c in $commands; do
  help=$("$toonface" "$c" --help) || fail "$c --help exits non-zero"
  [ -n "$help" ] || fail "$c --help is empty"
  files=()
  case $c in
    voices) files=() ;;  # in cmd_say.cpp beside say; it takes no options
    sheet) files=() ;;  # beside shot in cmd_shot.cpp, whose options it shares but --expr, --yaw
    bench) files=("$src"/bench_*.cpp "$src/cmd_bench.cpp") ;;
    *) files=("$src/cmd_$c.cpp") ;;
  esac
  # Options shared through scene_arg.cpp, where the command takes them.
  if [ ${#files[@]} -gt 0 ] && grep -q 'takeSceneArgs' "${files[@]}"; then
    grep -q -- "--face" <<<"$help" || fail "$c takes --face (takeSceneArgs) but its --help does not say so"
  fi
  if [ ${#files[@]} -gt 0 ] && grep -q 'applySize' "${files[@]}"; then
    grep -q -- "--size" <<<"$help" || fail "$c takes --size (applySize) but its --help does not say so"
  fi
  if [ ${#files[@]} -gt 0 ] && grep -q 'fpsOption' "${files[@]}"; then
    grep -q -- "--fps" <<<"$help" || fail "$c takes --fps but its --help does not say so"
  fi
  for o in $([ ${#files[@]} -eq 0 ] || options_in "${files[@]}"); do
    grep -q -- "$o\b" <<<"$help" || fail "$c takes $o but its --help does not name it"
  done
  # Each option the help names is known to the command (an unknown one is refused by name).
  for o in $(grep -oE -- '--[a-z][a-z-]+' <<<"$help" | sort -u); do
    case $o in --help) continue ;; esac
    set +e
    err=$("$toonface" "$c" "$o" </dev/null 2>&1 >/dev/null)
    set -e
    grep -q "unknown option $o" <<<"$err" && fail "$c --help names $o, but $c refuses it"
  done
done
echo "cli help: all passed"
