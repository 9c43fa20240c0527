#!/usr/bin/env bash
# The README's pictures are current: tools/pictures makes them again from this build and each
# must match the committed one in docs/pictures/ within a tolerance (the rasteriser may differ
# slightly between machines; a changed face, set or renderer differs far more).
# usage: pictures.sh TOONFACE SOURCE_DIR
set -euo pipefail
toonface=$(realpath "$1")
src=$(realpath "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$src/tools/pictures" "$toonface" "$work" >"$work/out" || fail "tools/pictures: $(cat "$work/out")"
for name in sheet-pip.png sheet-olli.png sheet-bo.png talk-strip.png talk.gif prepare.png; do
  [ -s "$work/$name" ] || fail "tools/pictures made no $name"
  [ -s "$src/docs/pictures/$name" ] || fail "docs/pictures/$name is not committed"
  grep >/dev/null "docs/pictures/$name" "$src/README.md" || fail "README.md does not show $name"
done
# The committed pictures stay small.
total=$(du -cb "$src"/docs/pictures/* | tail -1 | cut -f1)
[ "$total" -lt 600000 ] || fail "docs/pictures/ holds $total bytes (keep it under 600 kB)"

python3 - "$work" "$src/docs/pictures" <<'PY' || fail "a picture differs from the committed one: run tools/pictures and commit docs/pictures/"
import subprocess, sys
made, kept = sys.argv[1], sys.argv[2]
def frames(path):
    probe = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-show_entries",
                            "stream=width,height", "-of", "csv=p=0", path],
                           capture_output=True, text=True, check=True).stdout.split(",")
    raw = subprocess.run(["ffmpeg", "-nostdin", "-loglevel", "error", "-i", path, "-f", "rawvideo",
                          "-pix_fmt", "rgb24", "-"], capture_output=True, check=True).stdout
    return (int(probe[0]), int(probe[1])), raw
bad = False
for name in ["sheet-pip.png", "sheet-olli.png", "sheet-bo.png", "talk-strip.png", "talk.gif",
             "prepare.png"]:
    (size_a, a), (size_b, b) = frames(f"{made}/{name}"), frames(f"{kept}/{name}")
    if size_a != size_b or len(a) != len(b):
        print(f"{name}: {size_a} x {len(a)} bytes made, {size_b} x {len(b)} committed")
        bad = True
        continue
    mean = sum(abs(x - y) for x, y in zip(a, b)) / len(a) / 255
    pixels = len(a) // 3
    far = sum(1 for i in range(0, len(a), 3)
              if max(abs(a[i] - b[i]), abs(a[i + 1] - b[i + 1]), abs(a[i + 2] - b[i + 2])) > 48)
    print(f"{name}: mean difference {mean:.4f}, {far} of {pixels} pixels far off")
    if mean > 0.01 or far > 0.005 * pixels:
        bad = True
sys.exit(1 if bad else 0)
PY
echo "cli pictures: all passed"
