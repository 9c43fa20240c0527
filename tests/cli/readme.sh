#!/usr/bin/env bash
# Every command line of the README's tour, run as a newcomer would from the checkout, so that the
# README never shows a command that fails: `tools/run` is the built toonface (what tools/run runs
# once it has installed and built), lines run in a copy of the workspace's layout (the checkout's
# faces/ and expressions/ and ../shared beside it) so that their outputs land in a temporary
# folder; standard input holds a short conversation; editor lines get a script that quits.
# usage: readme.sh TOONFACE CHECKOUT
# SPDX-License-Identifier: GPL-3.0-or-later
set -euo pipefail
toonface=$(realpath "$1")
checkout=$(realpath "$2")
fail() { echo "FAIL: $*" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

mkdir -p "$work/ws/toonface"
ln -s "$(realpath "$checkout/../shared")" "$work/ws/shared"
for d in faces expressions engine; do ln -s "$checkout/$d" "$work/ws/toonface/$d"; done
mkdir -p "$work/bin"
# tools/run with no arguments is the chat; with arguments, toonface with them.
cat >"$work/bin/run" <<EOT
#!/bin/sh
if [ \$# -eq 0 ]; then exec "$toonface" chat; fi
exec "$toonface" "\$@"
EOT
chmod +x "$work/bin/run"
printf 'quit!\n' >"$work/quit.txt"

# The tour: the sh block under "## A tour of the command line"; each line that starts a command.
tour=$(awk '/^## A tour of the command line/ {on = 1} on && /^```sh/ {block = 1; next}
  block && /^```/ {exit} block' "$checkout/README.md" | grep -E '^(tools/run|xvfb-run)')
[ "$(wc -l <<<"$tour")" -ge 30 ] || fail "the tour has only $(wc -l <<<"$tour") lines"

cd "$work/ws/toonface"
unset DISPLAY WAYLAND_DISPLAY
n=0
while IFS= read -r line; do
  # Drop the comment (" # ..."; a '#' inside a word, as in FILE#LABEL, stays).
  cmd=$(sed -E 's/[[:space:]]+#[[:space:]].*$//' <<<"$line")
  cmd=${cmd//tools\/run/$work/bin/run}
  case "$line" in
    *"tools/run editor"*)
      cmd="$cmd --script $work/quit.txt"
      [[ "$cmd" == xvfb-run* ]] || cmd="xvfb-run -a $cmd"
      ;;
  esac
  n=$((n + 1))
  set +e
  printf 'hello\nI am sad today\nquit\n' | timeout 300 bash -c "$cmd" >"$work/out.$n" 2>"$work/err.$n"
  rc=$?
  set -e
  [ "$rc" -eq 0 ] || fail "README line exits $rc: $line
$(tail -5 "$work/err.$n")"
done <<<"$tour"

# What some lines made.
[ -s hallo.mp4 ] || fail "say --out hallo.mp4 made no video"
[ -s test.mp4 ] && [ -s sheet.png ] && [ -s pip.png ] && [ -s olli.jpg ] || fail "pictures and videos missing"
[ -s pip-surprised-brow.glb ] && [ -s joy.expr ] && [ -d my-sets ] || fail "edit/convert outputs missing"
[ -s talk.txt ] || fail "chat --log wrote no transcript"
ls toonface-out/*.mp4 >/dev/null || fail "the headless chat wrote no video"
echo "cli readme: all $n tour lines passed"
