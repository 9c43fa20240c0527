#!/usr/bin/env bash
# toonface serve's chat page in headless Chromium (engine/web/page/test/serve.mjs): it loads with
# no console error, the face is drawn, a line typed and Enter gives the reply as text, Web Audio
# plays it and the mouth moves on the canvas; Enter → first mouth motion measured in the page.
# TOON_SHOT=FILE.png keeps the screenshot taken mid-reply.
# usage: serve_browser.sh TOONFACE CHECKOUT
# SPDX-License-Identifier: GPL-3.0-or-later
set -euo pipefail
toonface=$(realpath "$1")
src=$(realpath "$2")
page=$src/engine/web/page
work=$(mktemp -d)
server=
cleanup() {
  [ -z "$server" ] || kill "$server" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
[ -d "$page/node_modules/puppeteer-core" ] ||
  fail "engine/web/page/node_modules is missing: run npm ci there (tools/test does)"
[ -x /usr/bin/chromium ] || fail "no /usr/bin/chromium (tools/packages-web.txt names it)"
[ -f "$src/build-wasm/web/toonface_face.wasm" ] ||
  fail "no WebAssembly module in build-wasm/web: run tools/web-build (tools/test does)"

mkfifo "$work/url"
TOONFACE_DATA=$src "$toonface" serve --port 0 --quiet >"$work/url" 2>"$work/err" &
server=$!
read -r -t 60 url <"$work/url" || fail "toonface serve printed no URL: $(cat "$work/err")"
case "$url" in http://127.0.0.1:*/) ;; *) fail "toonface serve printed '$url'" ;; esac
shot=${TOON_SHOT:-$work/shot.png}
(cd "$page" && node test/serve.mjs "$url" "$shot") || fail "the chat page does not work as it should (above)"
[ -s "$shot" ] || fail "no screenshot"
kill "$server"
wait "$server" || fail "toonface serve did not end cleanly on SIGTERM: $(cat "$work/err")"
server=
echo "web serve browser: ok"
