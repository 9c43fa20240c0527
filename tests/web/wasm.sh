#!/usr/bin/env bash
# The page's WebAssembly module (build-wasm/web, tools/web-build) in headless Chromium through
# engine/web/page/src/live_face.js: bad bytes give one-line errors; pip's vertex positions for
# an open jaw on the viseme aa equal the native deformation's (toon_deform_dump); the FAP track
# samples as the animator does; the face is drawn in the cel look and moves, as the desktop
# renderer draws it (toonface shot) but for a few pixels, a textured skin too; no console errors.
# Prints the module's size and its deform time per frame against `toonface bench deform`'s.
# TOON_SHOT=FILE.png keeps the screenshot, TOON_DIFF=FILE.png the desktop picture with the pixels
# that differ in red.
# usage: wasm.sh TOON_DEFORM_DUMP TOONFACE CHECKOUT WEB_DIR
# SPDX-License-Identifier: GPL-3.0-or-later
set -euo pipefail
dump=$(realpath "$1")
toonface=$(realpath "$2")
src=$(realpath "$3")
web=$4
page=$src/engine/web/page
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
[ -d "$page/node_modules/puppeteer-core" ] ||
  fail "engine/web/page/node_modules is missing: run npm ci there (tools/test does)"
[ -x /usr/bin/chromium ] || fail "no /usr/bin/chromium (tools/packages-web.txt names it)"
[ -f "$web/toonface_face.js" ] && [ -f "$web/toonface_face.wasm" ] ||
  fail "no WebAssembly module in $web: run tools/web-build (tools/test does)"
web=$(realpath "$web")

face=$src/faces/models/pip.glb
# The viseme aa from pip's own set, the jaw opened further (FAP 3, open_jaw, in MNS units).
aa=$(grep '# aa$' "$src/expressions/sets/pip/visemes.expr" | sed 's/ *#.*//')
[ "$(echo "$aa" | wc -w)" = 68 ] || fail "no 68-value line for aa in expressions/sets/pip/visemes.expr"
line=$(echo "$aa" | awk '{ $3 = $3 + 300; print }')
"$dump" "$face" "$line" >"$work/native.json" || fail "toon_deform_dump failed on $face"
"$dump" --textured "$face" "$work/textured.glb" || fail "toon_deform_dump --textured failed on $face"
"$toonface" bench deform --face "$face" --frames 200 --json >"$work/bench.json" ||
  fail "toonface bench deform failed"
echo "$line  # open" >"$work/line.expr"
"$toonface" shot --face "$face" --expr "$work/line.expr" --size 640x480 --background EBEFF7 \
  -o "$work/desktop.png" >/dev/null || fail "toonface shot failed"
shot=${TOON_SHOT:-$work/shot.png}
(cd "$page" && node test/wasm.mjs "$web" "$face" "$src/faces/models/olli.glb" "$work/textured.glb" "$line" "$work/native.json" "$shot" \
  "$work/desktop.png" "$work/bench.json") ||
  fail "the WebAssembly face does not work as it should (above)"
[ -s "$shot" ] || fail "no screenshot"
echo "web wasm: ok"
