#!/usr/bin/env bash
# toonface editor under a virtual X display, driven by a script: it opens a face, sets sliders,
# saves an expression, an animation and a face, and takes a screenshot; the files hold exactly the
# values set and the screenshot shows the panel and the face. Unsaved work stops a plain quit.
# usage: editor.sh TOONFACE   (run under xvfb-run by ctest)
set -euo pipefail
toonface=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
cd "$work"

cat >session.txt <<'S'
# press the lower lip's button, move two sliders, save the expression
object lip.lower
fap raise_b_midlip 150
object skin
fap open_jaw 420
save-expression mine.expr open
# an animation: the expression at 0, neutral at 1
key 0
reset
key 1
duration 2.5
interpolation smooth
move-key 1 0.8
save-animation talk.anim
render-video talk.mp4
# a new face: the chin 3 mm lower
move-point 2.1 0 -0.003 0
save-face chin.glb
undo
redo
time 0.25
tab fap
screenshot shot.png
quit!
S
"$toonface" editor --script session.txt 2>err || fail "the scripted session failed: $(cat err)"

# The expression holds exactly what was set (FAP 5 = 150, FAP 3 = 420, the rest 0).
want="0 0 420 0 150$(printf ' 0%.0s' $(seq 6 68))  # open"
[ "$(cat mine.expr)" = "$want" ] || fail "mine.expr: $(cat mine.expr)"
grep >/dev/null '^duration 2.5$' talk.anim && grep >/dev/null '^interpolation smooth$' talk.anim ||
  fail "talk.anim header: $(head -3 talk.anim)"
grep >/dev/null "^key 0 = 0 0 420 0 150 0 " talk.anim || fail "talk.anim key 0: $(grep '^key 0' talk.anim | cut -c1-60)"
grep >/dev/null "^key 0.8 = 0 0 0 0 0 " talk.anim || fail "talk.anim key 0.8: $(grep '^key' talk.anim | cut -c1-60)"
"$toonface" play talk.anim --size 32x32 --out anim.mp4 >/dev/null || fail "the saved animation does not play"
# the editor's own render of it: 2.5 s at 25 fps, and the window went on (the screenshot below)
frames=$(ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=nb_read_frames -of csv=p=0 talk.mp4)
[ "$frames" = 62 ] || [ "$frames" = 63 ] || fail "the editor's video has $frames frames, not 2.5 s × 25"
"$toonface" face check chin.glb | grep >/dev/null 'ok, can be animated' || fail "chin.glb does not check"

# The face tab's proposal: the nose tip moved 4 mm up, the other points proposed from the anchors
# (face fit's layout), saved; the nose's other points followed, the anchors stayed.
cat >propose.txt <<'S'
move-point 9.3 0 0.004 0
propose-points
tab face
screenshot propose.png
save-face proposed.glb
quit
S
"$toonface" editor --script propose.txt 2>err || fail "the proposal session failed: $(cat err)"
"$toonface" face check --points proposed.glb >proposed.txt || fail "proposed.glb does not check"
"$toonface" face check --points "$("$toonface" face list | head -1)" >pip.txt ||
  fail "pip's points"
python3 - <<'PY' || fail "the proposal did not follow the moved nose tip"
def points(f):
    return {w[1]: [float(v) for v in w[3:]] for w in (l.split() for l in open(f))
            if len(w) == 6 and w[0] == "fp"}
a, b = points("pip.txt"), points("proposed.txt")
assert abs(b["9.3"][1] - a["9.3"][1] - 0.004) < 1e-5, (a["9.3"], b["9.3"])
assert all(abs(x - y) < 1e-6 for x, y in zip(a["3.5"], b["3.5"])), (a["3.5"], b["3.5"])
moved = [k for k in a if k != "9.3" and max(abs(x - y) for x, y in zip(a[k], b[k])) > 1e-4]
assert len(moved) > 20, moved
PY

# The screenshot: the panel on the left, the face (skin tones) on the right.
[ -s shot.png ] || fail "no screenshot"
ffmpeg -nostdin -v error -i shot.png -f rawvideo -pix_fmt rgb24 shot.rgb
size=$(ffprobe -v error -show_entries stream=width,height -of csv=p=0:s=x shot.png)
python3 - "$size" <<'PY' || fail "the screenshot does not show the panel and the face"
import sys
w, h = map(int, sys.argv[1].split('x'))
px = open("shot.rgb", "rb").read()
def at(x, y):
    i = 3 * (y * w + x)
    return px[i], px[i + 1], px[i + 2]
panel = [at(x, y) for x in range(5, 390, 7) for y in range(5, h - 5, 7)]
face = [at(x, y) for x in range(420, w - 5, 7) for y in range(5, h - 5, 7)]
distinct_panel = len(set(panel))
skin = sum(1 for r, g, b in face if r > g > b and r > 150)
print(f"  panel: {distinct_panel} colours sampled; face side: {skin} skin-toned samples of {len(face)}")
# (27 % here; a mesh drawn with stale indices after a face edit fell to 14 %)
sys.exit(0 if distinct_panel > 4 and skin > len(face) // 5 else 1)
PY

# Unsaved work: a plain quit refuses and names what is unsaved; a bad command names its line.
printf 'fap open_jaw 100\nquit\n' >unsaved.txt
printf 'fap open_jaw 100\nwiggle the nose\nquit!\n' >bad.txt
set +e
"$toonface" editor --script unsaved.txt 2>e1; rc1=$?
"$toonface" editor --script bad.txt 2>e2; rc2=$?
set -e
[ $rc1 = 1 ] && grep >/dev/null 'unsaved.txt:2:1: unsaved changes (expression)' e1 || fail "unsaved quit: $(cat e1)"
[ $rc2 = 1 ] && grep >/dev/null 'bad.txt:2:' e2 || fail "bad command: $(cat e2)"

# A script without quit ends by itself; a screenshot that cannot be written fails once, not every
# frame after.
printf 'fap open_jaw 100
' >noquit.txt
printf 'screenshot /nonexistent/folder/x.png
fap open_jaw 10
fap open_jaw 20
' >badshot.txt
set +e
timeout 60 "$toonface" editor --script noquit.txt 2>e3; rc3=$?
timeout 60 "$toonface" editor --script badshot.txt 2>e4; rc4=$?
set -e
[ $rc3 = 0 ] || fail "a script without quit: exit $rc3 (124: it never ended): $(cat e3)"
[ $rc4 = 1 ] && [ "$(grep -c 'x.png' e4)" = 1 ] || fail "a failing screenshot: exit $rc4: $(cat e4)"
echo "editor: ok"
