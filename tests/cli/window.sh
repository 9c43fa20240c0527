#!/usr/bin/env bash
# toonface play in a real GLFW window on a virtual X display (Xvfb): the window opens, shows the
# face (a screenshot of the display is not blank) and closes by itself at the end of the file.
# usage: window.sh TOONFACE   (run under xvfb-run by ctest)
set -euo pipefail
toonface=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
[ -n "${DISPLAY:-}" ] || fail "needs a display (ctest runs this under xvfb-run)"

printf '0 0 400 %s\n' "$(printf '0 %.0s' $(seq 4 68))" >"$work/open.expr"
"$toonface" play "$work/open.expr" --hold 3 >"$work/out" 2>&1 &
pid=$!
sleep 1.5
ffmpeg -v error -f x11grab -video_size 640x480 -i "$DISPLAY" -frames:v 1 -f rawvideo -pix_fmt gray "$work/screen.gray"
wait $pid || fail "play in a window failed: $(cat "$work/out")"
# The screen holds the face: many grey levels, not one colour.
levels=$(od -An -v -tu1 -w1 "$work/screen.gray" | sort -u | wc -l)
[ "$levels" -gt 20 ] || fail "the window shows $levels grey levels; expected the face"
echo "window: ok ($levels grey levels)"

# say in a window: the speech plays into the null sink, the mouth moves on its clock, the window
# closes by itself after the speech.
"$toonface" say "Hello there, how are you?" --null-audio >"$work/say" 2>&1 &
pid=$!
sleep 1.2
ffmpeg -v error -f x11grab -video_size 640x480 -i "$DISPLAY" -frames:v 1 -f rawvideo -pix_fmt gray "$work/say.gray"
wait $pid || fail "say in a window failed: $(cat "$work/say")"
grep >/dev/null 'null sink' "$work/say" || fail "say does not say where the sound goes: $(cat "$work/say")"
levels=$(od -An -v -tu1 -w1 "$work/say.gray" | sort -u | wc -l)
[ "$levels" -gt 20 ] || fail "the say window shows $levels grey levels; expected the face"
echo "say window: ok"
