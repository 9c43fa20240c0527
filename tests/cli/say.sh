#!/usr/bin/env bash
# toonface say and voices, run as a user would: a sentence's video has duration × fps frames and
# an audio track as long as its WAV; the .fap stream checks and moves the mouth; bad input is named.
# usage: say.sh TOONFACE
set -euo pipefail  # (greps read their whole input: a grep -q that stops early would SIGPIPE the
                   # command before it, and pipefail would call that a failure)
toonface=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
probe() { ffprobe -v error -select_streams "$2" -show_entries "$3" -of csv=p=0 "$1"; }

"$toonface" voices | grep >/dev/null '^en-us ' || fail "voices lists en-us"
text="Hello there. My name is Pip, and I like to talk."

"$toonface" say "$text" --out "$work/s.wav" >"$work/out"
grep -q 'at 22050 Hz' "$work/out" || fail "say to WAV: $(cat "$work/out")"
wav_s=$(probe "$work/s.wav" a:0 stream=duration)

"$toonface" say "$text" --size 160x120 --mood joy --out "$work/s.mp4" >"$work/out"
frames=$(ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=nb_read_frames -of csv=p=0 "$work/s.mp4")
expected=$(python3 -c "print(round($wav_s * 25))")
[ "$frames" = "$expected" ] || fail "s.mp4 has $frames frames; the speech is $wav_s s = $expected at 25 fps"
audio_s=$(probe "$work/s.mp4" a:0 stream=duration)
python3 -c "import sys; sys.exit(0 if abs($audio_s - $wav_s) < 0.06 else 1)" ||
  fail "the video's audio lasts $audio_s s, the WAV $wav_s s"
[ "$(probe "$work/s.mp4" a:0 stream=codec_name)" = aac ] || fail "the audio is not AAC"
ls "$work" | grep >/dev/null 'audio.wav\|\.part' && fail "temporary files were left behind: $(ls "$work")"

# The FAP stream other MPEG-4 players can play: checks, and the jaw moves.
"$toonface" say "$text" --out "$work/s.fap" --fps 30 >/dev/null
"$toonface" fap check "$work/s.fap" | grep >/dev/null ': ok' || fail "s.fap does not check"
"$toonface" fap info "$work/s.fap" | grep >/dev/null 'fps: *30' || fail "s.fap is not at 30 fps"
"$toonface" fap info "$work/s.fap" | grep -Eq 'open_jaw .*max +[1-9][0-9]{2}' || fail "the jaw does not open in s.fap"

# A folder: PNG frames and the audio beside them.
"$toonface" say "Hi." --size 64x64 --out "$work/dir/" >/dev/null
[ -s "$work/dir/audio.wav" ] && [ -s "$work/dir/frame_00000.png" ] || fail "say into a folder"

# A voice that is not there falls back and says so.
"$toonface" say "hello" --voice xx-nowhere --out "$work/x.wav" 2>"$work/err" >/dev/null
grep -q "voice 'xx-nowhere' is not installed" "$work/err" || fail "fallback notice: $(cat "$work/err")"

# Headless without --out: written to toonface-out/ and said so.
(cd "$work" && env -u DISPLAY -u WAYLAND_DISPLAY "$toonface" say "Hi." --size 32x32 2>err >/dev/null)
grep -q 'no display; writing toonface-out/say.mp4' "$work/err" || fail "headless say: $(cat "$work/err")"

# An interrupted video render leaves nothing beside its target and the old file as it was: a
# stand-in ffmpeg that never reads its frames holds the render; SIGTERM, SIGINT and SIGHUP then
# remove the private temporary folder (WAV and part file with it) and end toonface by the signal.
# (python3 gives the background job the default SIGINT that a shell's & takes away.)
mkdir -p "$work/fake" "$work/sig"
printf '#!/bin/sh\nexec sleep 60\n' >"$work/fake/ffmpeg"
chmod +x "$work/fake/ffmpeg"
echo "the old take" >"$work/sig/take.mp4"
for sig in TERM INT HUP; do
  PATH="$work/fake:$PATH" python3 -c 'import os, signal, sys
signal.signal(signal.SIGINT, signal.SIG_DFL)
os.execv(sys.argv[1], sys.argv[1:])' "$toonface" say "$text" --size 320x240 --out "$work/sig/take.mp4" >/dev/null 2>&1 &
  pid=$!
  for _ in $(seq 200); do
    ls -A "$work/sig" | grep >/dev/null 'audio.wav' && break
    ls -A "$work/sig"/.take.mp4.tmp-* 2>/dev/null | grep >/dev/null 'audio.wav' && break
    sleep 0.05
  done
  sleep 0.3
  kill -"$sig" "$pid"
  set +e
  wait "$pid" 2>/dev/null; rc=$?  # (quiet: the shell would report the signal)
  set -e
  [ $rc -gt 128 ] || fail "SIG$sig: toonface did not end by the signal (exit $rc)"
  [ "$(ls -A "$work/sig")" = "take.mp4" ] || fail "SIG$sig left files beside the target: $(ls -A "$work/sig")"
  [ "$(cat "$work/sig/take.mp4")" = "the old take" ] || fail "SIG$sig: the old take was changed"
done

# --intensity scales the mood's emotion set (1.2 by default), --articulation the mouth shapes.
# The largest |value| of FAP N (1-68) over a .fap stream, through its expression lines:
peak() {
  "$toonface" fap convert "$1" "$1.expr" >/dev/null
  python3 -c 'import sys
rows = [l.split("#")[0].split() for l in open(sys.argv[1]) if l.strip() and not l.startswith("#")]
print(max(abs(int(r[int(sys.argv[2]) - 1])) for r in rows))' "$1.expr" "$2"
}
for i in 0.5 1.5; do
  "$toonface" say "Hello there." --mood anger --intensity $i --out "$work/i$i.fap" >/dev/null
done
"$toonface" say "Hello there." --mood anger --out "$work/idefault.fap" >/dev/null
low=$(peak "$work/i0.5.fap" 31) high=$(peak "$work/i1.5.fap" 31) default=$(peak "$work/idefault.fap" 31)
python3 -c "import sys; sys.exit(0 if $low > 0 and abs($high - 3 * $low) <= 3 and abs($default - 2.4 * $low) <= 3 else 1)" ||
  fail "anger's inner brows at --intensity 0.5, default (1.2), 1.5: $low $default $high"
"$toonface" say "Hello there." --articulation 0.6 --out "$work/a0.6.fap" >/dev/null
"$toonface" say "Hello there." --articulation 1.5 --out "$work/a1.5.fap" >/dev/null
subtle=$(peak "$work/a0.6.fap" 3) broad=$(peak "$work/a1.5.fap" 3)
python3 -c "import sys; sys.exit(0 if 0 < $subtle and 2.3 * $subtle < $broad else 1)" ||
  fail "the jaw at --articulation 0.6 and 1.5: $subtle $broad"

set +e
"$toonface" say "hi" --intensity 2 --out "$work/x.wav" 2>"$work/e4"; rc4=$?
"$toonface" say "hi" --articulation -1 --out "$work/x.wav" 2>"$work/e5"; rc5=$?
"$toonface" say 2>"$work/e1"; rc1=$?
"$toonface" say "  " --out "$work/blank.mp4" 2>"$work/e6"; rc6=$?
"$toonface" say "hi" --rate 9 2>"$work/e2"; rc2=$?
"$toonface" say "hi" --face "$work/none.glb" --out "$work/n.mp4" 2>"$work/e3"; rc3=$?
set -e
[ $rc1 -eq 2 ] && grep -q 'needs the TEXT' "$work/e1" || fail "no text: $(cat "$work/e1")"
[ $rc2 -eq 2 ] && grep -q 'rate' "$work/e2" || fail "bad rate: $(cat "$work/e2")"
[ $rc3 -eq 1 ] && grep -q 'none.glb' "$work/e3" || fail "missing face: $(cat "$work/e3")"
[ $rc4 -eq 2 ] && grep -q 'intensity' "$work/e4" || fail "intensity out of range: $(cat "$work/e4")"
[ $rc5 -eq 2 ] && grep -q 'articulation' "$work/e5" || fail "articulation out of range: $(cat "$work/e5")"
[ $rc6 -eq 2 ] && grep -q 'nothing to say' "$work/e6" && [ ! -e "$work/blank.mp4" ] ||
  fail "blank text: $(cat "$work/e6")"
echo "say: ok"
