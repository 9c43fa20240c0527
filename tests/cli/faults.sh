#!/usr/bin/env bash
# Faults met for real: ffmpeg killed mid-encode (found as the render's child by its parent pid) —
# a clear one-line error naming the signal, exit 1, the video that was there before unchanged and
# nothing left beside it.
# usage: faults.sh TOONFACE
set -euo pipefail
toonface=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
command -v ffmpeg >/dev/null || fail "ffmpeg is not installed (tools/test installs it)"

mkdir "$work/out"
printf 'the video that was here before\n' >"$work/out/take.mp4"
before=$(md5sum <"$work/out/take.mp4")
printf '0 0 400 %s\n' "$(printf '0 %.0s' $(seq 4 68))" >"$work/open.expr"
# Ten minutes of frames: far longer than it takes to kill ffmpeg.
"$toonface" play "$work/open.expr" --hold 600 --size 160x120 --out "$work/out/take.mp4" \
  >"$work/play.out" 2>"$work/play.err" &
pid=$!
# ffmpeg, the render's child, once it has written a part of the video into the temporary folder.
child=
for _ in $(seq 600); do
  child=$(pgrep -P $pid -x ffmpeg || true)
  if [ -n "$child" ] && find "$work/out" -name 'part.mp4' -size +0 | grep >/dev/null .; then break; fi
  kill -0 $pid 2>/dev/null || fail "play ended before ffmpeg could be killed: $(cat "$work/play.err")"
  sleep 0.1
done
[ -n "$child" ] || fail "no ffmpeg child of the render appeared in 60 s"
kill -9 "$child"
rc=0
timeout 60 tail --pid=$pid -f /dev/null || fail "play did not end after ffmpeg was killed"
wait $pid || rc=$?
[ $rc = 1 ] || fail "expected exit 1 after ffmpeg was killed, got $rc: $(cat "$work/play.err")"
[ "$(wc -l <"$work/play.err")" = 1 ] || fail "expected one error line: $(cat "$work/play.err")"
grep >/dev/null "take.mp4: ffmpeg was killed by signal 9 (Killed) after [0-9]* frames" "$work/play.err" ||
  fail "the error does not say ffmpeg was killed: $(cat "$work/play.err")"
grep >/dev/null "take.mp4 is unchanged" "$work/play.err" || fail "the error does not say the target is unchanged: $(cat "$work/play.err")"
[ "$(md5sum <"$work/out/take.mp4")" = "$before" ] || fail "the video that was there before changed"
[ "$(ls -A "$work/out")" = take.mp4 ] || fail "left beside the target: $(ls -A "$work/out")"
echo "faults: ffmpeg killed mid-encode: $(cat "$work/play.err")"

# A video over what is not a file: a FIFO, a device, a folder, or a link to one, is refused as
# every other save refuses it (one line, exit 1), and stays as it was. The device is a node of
# /dev/null's numbers made in the test's own folder where we may (root), else a link to
# /dev/null (which no one else can replace); the real /dev/null is never a target as root.
# (play, not say: say's early exit while the GL driver still loads can hang in Mesa's LLVM; the
# writer is the same.)
mkdir -p "$work/odd/folder.mp4" "$work/odd/real"
echo "mine" >"$work/odd/folder.mp4/keep.txt"
mkfifo "$work/odd/fifo.mp4"
ln -s real "$work/odd/folder-link.mp4"
ln -s fifo.mp4 "$work/odd/fifo-link.mp4"
if [ "$(id -u)" = 0 ]; then
  mknod "$work/odd/null" c 1 3
  ln -s null "$work/odd/device-link.mp4"
else
  ln -s /dev/null "$work/odd/device-link.mp4"
fi
odd_before=$(cd "$work/odd" && ls -lA --time-style=+ . folder.mp4 real | md5sum)
for name in fifo.mp4 folder.mp4 folder-link.mp4 fifo-link.mp4 device-link.mp4; do
  rc=0
  timeout 120 "$toonface" play "$work/open.expr" --size 32x24 --out "$work/odd/$name" \
    >"$work/odd.out" 2>"$work/odd.err" || rc=$?
  [ $rc = 1 ] || fail "a video over $name: exit $rc, not 1: $(cat "$work/odd.err")"
  [ "$(wc -l <"$work/odd.err")" = 1 ] || fail "a video over $name: not one line: $(cat "$work/odd.err")"
  grep >/dev/null "$name: is not a regular file" "$work/odd.err" ||
    fail "a video over $name: $(cat "$work/odd.err")"
done
[ "$(cd "$work/odd" && ls -lA --time-style=+ . folder.mp4 real | md5sum)" = "$odd_before" ] ||
  fail "a video replaced what is not a file: $(ls -lA "$work/odd")"
[ -p "$work/odd/fifo.mp4" ] || fail "the FIFO is no longer a FIFO"
echo "faults: a video over a FIFO, a device, a folder or links to them is refused"

# A folder take over an older, longer one leaves exactly the new take's frames and sound; a folder
# that holds anything else (a file of the user's) is refused and left as it was.
long="Hello there. This is a longer take, of a few seconds, that leaves many frames behind it."
"$toonface" say "$long" --size 32x24 --out "$work/take/" >/dev/null
"$toonface" say "Hi." --size 32x24 --out "$work/fresh/" >/dev/null
long_frames=$(ls "$work/take" | grep -c '^frame_')
short_frames=$(ls "$work/fresh" | grep -c '^frame_')
[ "$long_frames" -gt $((2 * short_frames)) ] || fail "the long take is not longer: $long_frames, $short_frames"
"$toonface" say "Hi." --size 32x24 --out "$work/take/" >/dev/null
[ "$(ls -A "$work/take")" = "$(ls -A "$work/fresh")" ] ||
  fail "a short take over a long one left $(ls "$work/take" | grep -c '^frame_') frames, not $short_frames"
cmp -s "$work/take/audio.wav" "$work/fresh/audio.wav" || fail "the folder's audio.wav is not the new take's"
[ "$(ls -A "$work")" = "$(ls -A "$work" | grep -v '\.tmp-')" ] || fail "left beside the folder: $(ls -A "$work")"
echo "mine" >"$work/take/notes.txt"
take_before=$(cd "$work/take" && md5sum -- * | md5sum)
rc=0
timeout 120 "$toonface" play "$work/open.expr" --size 32x24 --out "$work/take/" >/dev/null \
  2>"$work/take.err" || rc=$?
[ $rc = 1 ] && [ "$(wc -l <"$work/take.err")" = 1 ] && grep >/dev/null 'holds notes.txt' "$work/take.err" ||
  fail "a folder with a file of the user's: exit $rc: $(cat "$work/take.err")"
[ "$(cd "$work/take" && md5sum -- * | md5sum)" = "$take_before" ] || fail "the refused folder changed"
echo "faults: a folder take replaces an older one whole, and refuses a folder with other files"
