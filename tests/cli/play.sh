#!/usr/bin/env bash
# toonface play, shot and sheet, run as a user would: videos have duration × fps frames, folders
# hold that many PNGs, bad input is named and exits non-zero.
# usage: play.sh TOONFACE SAMPLES_DIR
set -euo pipefail
toonface=$(realpath "$1")
samples=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
frames() { ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=nb_read_frames \
  -of csv=p=0 "$1"; }

"$toonface" play --help | grep >/dev/null 'toonface play FILE' || fail "play --help"

# A .fap stream at its own rate: xface_joy has 108 frames at 25 fps.
"$toonface" play "$samples/xface_joy.fap" --size 160x120 --out "$work/joy.mp4" >"$work/out"
grep -q '108 frames at 25 fps' "$work/out" || fail "play reports the frames: $(cat "$work/out")"
[ "$(frames "$work/joy.mp4")" = 108 ] || fail "joy.mp4 has $(frames "$work/joy.mp4") frames, not 108"

# An .anim to a folder of PNG frames: 1.2 s at 10 fps = 12 frames.
printf '0 0 500 %s\n' "$(printf '0 %.0s' $(seq 4 68))" >"$work/open.expr"
cat >"$work/a.anim" <<'ANIM'
duration 1.2
interpolation smooth
key 0 = 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0
key 0.5 open.expr
key 1 = 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0
ANIM
"$toonface" play "$work/a.anim" --fps 10 --size 64x64 --mood joy --idle --out "$work/frames/" >/dev/null
[ "$(ls "$work/frames" | grep -c '^frame_.*\.png$')" = 12 ] || fail "a.anim gave $(ls "$work/frames" | wc -l) frames, not 12"
cmp -s "$work/frames/frame_00000.png" "$work/frames/frame_00006.png" && fail "the animation does not move"

# One expression line is held (--hold seconds).
"$toonface" play "$work/open.expr" --hold 0.4 --size 64x64 --out "$work/held.mp4" >/dev/null
[ "$(frames "$work/held.mp4")" = 10 ] || fail "held.mp4 has $(frames "$work/held.mp4") frames, not 10"

# Without a display and without --out, play renders into toonface-out/ and says so.
(cd "$work" && env -u DISPLAY -u WAYLAND_DISPLAY "$toonface" play open.expr --hold 0.2 --size 32x32 2>err >/dev/null)
grep -q 'no display; rendering to toonface-out/open.mp4' "$work/err" || fail "headless play: $(cat "$work/err")"
[ -s "$work/toonface-out/open.mp4" ] || fail "headless play wrote no video"

# shot and sheet.
"$toonface" shot --expr "$work/open.expr" --size 80x60 -o "$work/shot.png" | grep >/dev/null '80x60' || fail "shot"
"$toonface" sheet --size 64x64 -o "$work/sheet.png" | grep >/dev/null '384x' || fail "sheet is 6 cells wide"
# a bundled face by its name, and a file of that name first where there is one
"$toonface" shot --face olli --size 40x30 -o "$work/olli.png" | grep >/dev/null '40x30' || fail "--face olli"
(cd "$work" && printf 'junk' >bo && ! "$toonface" shot --face bo --size 40x30 -o bo.png 2>"$work/ebo") ||
  fail "a file named bo beside was not taken first"
grep >/dev/null '^bo: ' "$work/ebo" || fail "the file bo is not named: $(cat "$work/ebo")"
"$toonface" shot --background 203040 --size 32x32 -o "$work/bg.png" >/dev/null
corner=$(ffmpeg -nostdin -v error -i "$work/bg.png" -f rawvideo -pix_fmt rgb24 - | head -c 3 | od -An -tx1 | tr -d ' ')
[ "$corner" = 203040 ] || fail "--background 203040 gave a corner of $corner"

# Bad input: named, non-zero, nothing half-written.
set +e
"$toonface" play "$work/missing.fap" --out "$work/m.mp4" 2>"$work/e1"; rc1=$?
printf 'duration 1\nkey 0 = 1 2\n' >"$work/bad.anim"
"$toonface" play "$work/bad.anim" --out "$work/b.mp4" 2>"$work/e2"; rc2=$?
PATH=/nonexistent "$toonface" play "$work/open.expr" --out "$work/n.mp4" 2>"$work/e3"; rc3=$?
"$toonface" play "$work/open.expr" --face "$work/nope.glb" --out "$work/f.mp4" 2>"$work/e4"; rc4=$?
"$toonface" play "$work/open.expr" --mood glee --out "$work/g.mp4" 2>"$work/e5"; rc5=$?
set -e
[ $rc1 -eq 1 ] && grep -q 'missing.fap' "$work/e1" || fail "missing file: $(cat "$work/e1")"
[ $rc2 -eq 1 ] && grep -q 'bad.anim:2:' "$work/e2" || fail "bad .anim: $(cat "$work/e2")"
[ $rc3 -eq 1 ] && grep -q 'ffmpeg is not installed' "$work/e3" || fail "no ffmpeg: $(cat "$work/e3")"
[ $rc4 -eq 1 ] && grep -q 'nope.glb' "$work/e4" && grep -q 'toonface face list' "$work/e4" || fail "missing face: $(cat "$work/e4")"
[ $rc5 -eq 2 ] && grep -q 'joy sadness' "$work/e5" || fail "bad mood: $(cat "$work/e5")"
ls "$work" | grep >/dev/null '\.part' && fail "a partial video was left behind"
echo "play: ok"
