#!/usr/bin/env bash
# The face subcommands and the generator, run as a user would.
# usage: face.sh TOONFACE FACEGEN SOURCE_DIR
set -euo pipefail
toonface=$1
facegen=$2
src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# The committed faces are what the generator makes.
"$facegen" --check "$src/faces/models" || fail "faces/models/ differs from what facegen makes"

"$toonface" face --help | grep >/dev/null 'face check' || fail "face --help"
"$toonface" face check >"$work/check" || fail "face check of the bundled faces"
grep -q 'pip.glb: ok, can be animated' "$work/check" || fail "pip checks"
grep -q 'olli.glb: ok, can be animated' "$work/check" || fail "olli checks"
grep -q 'bo.glb: ok, can be animated' "$work/check" || fail "bo checks"
grep -q '^  skin  *skin  *propagated' "$work/check" || fail "check lists the skin"

"$toonface" face edit "$src/faces/models/pip.glb" --move 4.3=0,0.004,0 --move 2.1=0,-0.003,0.001 -o "$work/pip2.glb" >/dev/null
"$toonface" face check "$work/pip2.glb" | grep >/dev/null 'ok, can be animated' || fail "edited face checks"

# Hostile faces: a folder where the face should be, and an image URI naming a file outside the
# face's folder (/etc/passwd), which a save would otherwise embed into the new face.
mkdir "$work/x.glb"
set +e
"$toonface" face check "$work/x.glb" >"$work/out" 2>&1; rc=$?
set -e
[ $rc -eq 1 ] && grep -q "x.glb: is a folder, not a file" "$work/out" || fail "a folder named .glb: $(cat "$work/out")"
"$toonface" face edit "$src/faces/models/pip.glb" --move 4.3=0,0.004,0 -o "$work/pip.gltf" >/dev/null
python3 - "$work/pip.gltf" "$work/hostile.gltf" <<'PY'
import json, sys
g = json.load(open(sys.argv[1]))
g.setdefault("images", []).append({"name": "skin", "uri": "/etc/passwd"})
g.setdefault("textures", []).append({"source": len(g["images"]) - 1})
g["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {"index": len(g["textures"]) - 1}
json.dump(g, open(sys.argv[2], "w"))
PY
set +e
"$toonface" face edit "$work/hostile.gltf" --move 4.3=0,0.004,0 -o "$work/stolen.glb" >"$work/out" 2>&1; rc=$?
set -e
[ $rc -eq 1 ] && grep -q "URI '/etc/passwd': is an absolute path" "$work/out" || fail "an image URI out of the folder: $(cat "$work/out")"
[ ! -e "$work/stolen.glb" ] || fail "a face with /etc/passwd embedded was written"


# A head as a new user brings it, written by a script (not facegen): one skin, lips fused, no
# lids, eyeballs, teeth or cavity. face check says everything at once and exits 0 with warnings.
python3 "$src/tests/face/script_face.py" "$work/scan.glb"
"$toonface" face check "$work/scan.glb" >"$work/check" || fail "a scan face with warnings exits 0"
grep >/dev/null 'warning: lips fused: [0-9]* edges' "$work/check" || fail "fused lips are named"
grep >/dev/null 'warning: no eyelids.*cannot blink' "$work/check" || fail "no lids is named"
grep >/dev/null 'warning: no mouth cavity' "$work/check" || fail "no cavity is named"
grep >/dev/null 'warning: no eyeballs' "$work/check" || fail "no eyeballs is named"
grep >/dev/null 'warning: no teeth' "$work/check" || fail "no teeth is named"
grep >/dev/null 'can be animated, with 6 warnings' "$work/check" || fail "the warnings are counted"
"$toonface" --json face check "$work/scan.glb" | grep >/dev/null '"warnings": \["no eyelids' ||
  fail "face check --json lists the warnings"

# face prepare cuts the lips, adds a cavity and lids; the result checks without those warnings.
"$toonface" face prepare "$work/scan.glb" -o "$work/prepared.glb" >"$work/prep" || fail "prepare"
grep >/dev/null 'cut the lip line: [0-9]* edges' "$work/prep" || fail "prepare cuts the lips"
grep >/dev/null 'added 4 lids' "$work/prep" || fail "prepare adds lids"
"$toonface" face check "$work/prepared.glb" >"$work/check2" || fail "the prepared face checks"
if grep 'lips fused\|no eyelids\|no mouth cavity' "$work/check2"; then fail "prepare left a warning"; fi
"$toonface" face prepare "$work/scan.glb" -o "$work/teeth.glb" --teeth --no-lids >"$work/prep2" ||
  fail "prepare --teeth"
grep >/dev/null 'added upper and lower teeth' "$work/prep2" || fail "prepare --teeth adds teeth"
if grep 'no teeth' "$work/prep2"; then fail "prepare --teeth left the teeth warning"; fi
grep >/dev/null 'no eyelids' "$work/prep2" || fail "--no-lids added lids"

# Dark red pixels (the mouth's inside) around the mouth of a 400x400 shot, and pixels that differ
# between two PNGs.
dark() { ffmpeg -v error -nostdin -i "$1" -vf crop=120:70:140:235 -f rawvideo -pix_fmt rgb24 - | python3 -c '
import sys
b = sys.stdin.buffer.read()
print(sum(1 for i in range(0, len(b), 3) if b[i] + b[i + 1] + b[i + 2] < 200 and b[i] > b[i + 1] + 10))'; }
differ() { python3 - "$1" "$2" <<'PY'
import subprocess, sys
raw = [subprocess.run(["ffmpeg", "-v", "error", "-nostdin", "-i", f, "-f", "rawvideo", "-pix_fmt",
                       "rgb24", "-"], capture_output=True, check=True).stdout for f in sys.argv[1:]]
print(sum(1 for i in range(0, len(raw[0]), 3) if raw[0][i:i + 3] != raw[1][i:i + 3]))
PY
}
# visemes convert on the prepared face: aa opens the mouth onto the cavity; before, it did not.
for f in scan prepared; do
  "$toonface" --quiet visemes convert --face "$work/$f.glb" -o "$work/sets-$f" >/dev/null
  "$toonface" shot --face "$work/$f.glb" --expr "$work/sets-$f/visemes.expr#aa" --size 400x400 \
    -o "$work/aa-$f.png" >/dev/null
done
before=$(dark "$work/aa-scan.png")
after=$(dark "$work/aa-prepared.png")
[ "$before" -lt 50 ] || fail "the fused scan shows an open mouth in aa ($before dark pixels)"
[ "$after" -gt 800 ] || fail "the prepared scan's aa shows no open mouth ($after dark pixels)"
# A blink (FAPs 19 and 20 at 1024): nothing on the scan, the lids close on the prepared face.
python3 -c "print(' '.join(['0'] * 18 + ['1024', '1024'] + ['0'] * 48) + '  # blink')" >"$work/blink.expr"
for f in scan prepared; do
  "$toonface" shot --face "$work/$f.glb" --size 300x300 -o "$work/open-$f.png" >/dev/null
  "$toonface" shot --face "$work/$f.glb" --expr "$work/blink.expr" --size 300x300 \
    -o "$work/shut-$f.png" >/dev/null
done
[ "$(differ "$work/open-scan.png" "$work/shut-scan.png")" -eq 0 ] || fail "the scan blinked"
[ "$(differ "$work/open-prepared.png" "$work/shut-prepared.png")" -gt 1000 ] ||
  fail "the prepared face does not blink"

# A face made by docs/faces.md's Blender convention, written by the script: it loads with every
# feature point where the script put it (transforms, names, duplicate suffixes, a camera).
python3 "$src/tests/face/script_face.py" "$work/blender.glb" --blender --points "$work/blender.tsv"
"$toonface" face check --points "$work/blender.glb" >"$work/bcheck" || fail "the Blender face checks"
grep >/dev/null '^  Left_Eye  *eye.L  *eyeball' "$work/bcheck" || fail "Left_Eye is eye.L"
grep >/dev/null '^  Right_Eye.001  *eye.R  *eyeball' "$work/bcheck" || fail "Right_Eye.001 is eye.R"
grep >/dev/null '^  Head  *skin  *propagated' "$work/bcheck" || fail "Head is the skin"
python3 - "$work/bcheck" "$work/blender.tsv" <<'PY' || fail "the Blender face's points moved"
import sys
got = {}
for line in open(sys.argv[1]):
    w = line.split()
    if len(w) == 6 and w[0] == "fp":
        got[w[1]] = (w[2], [float(v) for v in w[3:]])
want = [l.split("\t") for l in open(sys.argv[2])]
assert len(got) == 84 == len(want), (len(got), len(want))
for k, x, y, z in want:
    d = max(abs(a - float(b)) for a, b in zip(got[k][1], (x, y, z)))
    assert d < 2e-5, (k, got[k], x, y, z)
assert got["3.5"][0] == "Left_Eye" and got["3.6"][0] == "Right_Eye.001" and got["9.3"][0] == "Head"
PY

# face fit: the 84 points proposed from 5 hints; the result is animatable; the report's table.
"$toonface" face fit "$work/scan.glb" -o "$work/fitted.glb" --hint 3.5=0.026,0.012,0.0937 \
  --hint 3.6=-0.026,0.012,0.0937 --hint 9.3=0,-0.018,0.1052 --hint 8.3=0.0231,-0.0411,0.0866 \
  --hint 8.4=-0.0231,-0.0411,0.0866 >"$work/fit" || fail "face fit"
grep >/dev/null '84 feature points proposed from 5 hints' "$work/fit" || fail "fit says what it did"
"$toonface" face check "$work/fitted.glb" | grep >/dev/null 'can be animated' || fail "fitted checks"
"$toonface" face fit --report >"$work/report" || fail "face fit --report"
grep >/dev/null '^pip  *5  *all  *84 ' "$work/report" || fail "the report has pip's row"
grep >/dev/null '^mean error with 5 hints over the 3 faces' "$work/report" || fail "the summary"
set +e
"$toonface" face fit "$work/scan.glb" -o "$work/x.glb" --hint 3.5=nan,0,0 2>"$work/err"; rc=$?
"$toonface" face prepare "$work/junk.glb" -o "$work/x.glb" 2>"$work/err2"; rc_prep=$?
set -e
[ $rc -eq 2 ] && grep >/dev/null 'expected FP=X,Y,Z' "$work/err" || fail "a bad --hint is refused"

set +e
"$toonface" face check "$work/nope.glb" >"$work/out" 2>&1; rc=$?
"$toonface" face edit "$src/faces/models/pip.glb" --move 4.3=0,0.004 -o "$work/x.glb" 2>"$work/err"; rc2=$?
printf 'not a face' >"$work/junk.glb"
"$toonface" face check "$work/junk.glb" >"$work/out2" 2>&1; rc3=$?
set -e
[ $rc -eq 1 ] && grep -q "nope.glb" "$work/out" || fail "a missing file is named, exit 1"
[ $rc2 -eq 2 ] && grep -q 'expected FP=DX,DY,DZ' "$work/err" || fail "a bad --move is refused"
[ $rc3 -eq 1 ] && grep -q 'junk.glb: not a readable glTF file' "$work/out2" || fail "junk is refused"
[ "$(wc -l <"$work/out2")" -eq 1 ] || fail "one line per error"
[ $rc_prep -eq 1 ] && grep >/dev/null "junk.glb" "$work/err2" || fail "prepare refuses junk"
echo "cli face: all passed"
