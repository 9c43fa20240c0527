#!/usr/bin/env bash
# tools/run and tools/test as a newcomer meets them, with fake dpkg-query, apt-get, sudo, id and
# cmake first on PATH: the install step asks for exactly the missing packages, goes on after
# success, and every failure ends in one line saying what failed and what to do.
# usage: install.sh CHECKOUT
# SPDX-License-Identifier: GPL-3.0-or-later
set -euo pipefail
checkout=$1
fail() { echo "FAIL: $*" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The scripts' temporary files go here, where the test can see what they leave.
export TMPDIR=$work/tmp
mkdir -p "$TMPDIR"

# A copy of the scripts in a checkout of their own, with a built "toonface" that says where it ran.
root=$work/ws/toonface
mkdir -p "$root/tools/lib" "$root/build/bin" "$work/ws/shared/mpeg4-samples" "$work/ws/shared/corpora/aiml"
cp "$checkout/tools/run" "$checkout/tools/test" "$checkout/tools/web-build" "$root/tools/"
cp "$checkout/tools/lib/common.sh" "$root/tools/lib/"
printf '# test list\nalpha\nbeta  # a comment\n\ngamma\ndelta\n' >"$root/tools/packages.txt"
printf '# web list\nweb1\n' >"$root/tools/packages-web.txt"
: >"$root/build/build.ninja"
cat >"$root/build/bin/toonface" <<'EOT'
#!/bin/sh
echo "toonface ran in $PWD with: $*"
EOT
chmod +x "$root/build/bin/toonface"

# The fakes. State lives in $FAKE (installed packages, whether the lists are fresh, a log).
fake=$work/fake
mkdir -p "$fake/bin"
export FAKE=$fake
cat >"$fake/bin/dpkg-query" <<'EOT'
#!/bin/bash
# dpkg-query -W -f=FORMAT PACKAGE: "ii " for installed, "rc " for removed; exit 1 (and a message on
# stderr) for a package it has never heard of, as the real one does.
pkg=${!#}
# With no package named: every installed package's status and what it provides.
case $pkg in -f=*) cat "$FAKE/provides" 2>/dev/null; exit 0 ;; esac
line=$(grep "^$pkg " "$FAKE/status" 2>/dev/null) || { echo "dpkg-query: no packages found matching $pkg" >&2; exit 1; }
printf '%s' "${line#* }"
EOT
cat >"$fake/bin/apt-get" <<'EOT'
#!/bin/bash
echo "apt-get $* [stdin=$(readlink /proc/$$/fd/0)] [frontend=${DEBIAN_FRONTEND:-unset}]" >>"$FAKE/log"
case " $* " in
  *" update "*)
    [ -z "${FAKE_UPDATE_FAILS:-}" ] || { echo "E: Failed to fetch http://deb.example/dists/bookworm/InRelease  Temporary failure resolving" >&2; exit 100; }
    touch "$FAKE/lists"; exit 0 ;;
  *" --print-uris "*)
    # Plans only: never installs (--assume-no did install where apt had no question to ask).
    [ -f "$FAKE/lists" ] || { echo "E: Unable to locate package ${!#}" >&2; exit 100; }
    echo "The following NEW packages will be installed:"
    echo "0 upgraded, 7 newly installed, 0 to remove and 0 not upgraded."
    echo "Need to get 2048 kB/12.3 MB of archives."
    echo "After this operation, 45.6 MB of additional disk space will be used."
    exit 0 ;;
  *" -y "*)
    [ -z "${FAKE_INSTALL_FAILS:-}" ] || { echo "E: Sub-process /usr/bin/dpkg returned an error code (1)" >&2; exit 100; }
    for p in "$@"; do case $p in -*|install) ;; *) echo "$p ii " >>"$FAKE/status" ;; esac; done
    exit 0 ;;
esac
echo "fake apt-get: unexpected call: $*" >&2; exit 99
EOT
cat >"$fake/bin/id" <<'EOT'
#!/bin/sh
echo "${FAKE_UID:-0}"
EOT
cat >"$fake/bin/cmake" <<'EOT'
#!/bin/sh
echo "cmake $*" >>"$FAKE/log"
[ -z "${FAKE_BUILD_FAILS:-}" ] || { echo "error: something.cpp:1: does not compile"; exit 1; }
EOT
# emscripten's compiler driver, there (Debian's package installed) until a case takes it away.
printf '#!/bin/sh\necho "emcc $*" >>"$FAKE/log"\n' >"$fake/bin/emcc"
cat >"$fake/bin/ctest" <<'EOT'
#!/bin/sh
echo "ctest $*" >>"$FAKE/log"
EOT
cat >"$fake/bin/npm" <<'EOT'
#!/bin/sh
# npm ci: "installs" node_modules in the current folder, or fails as an offline one does.
echo "npm $* [in $PWD] [skip=${PUPPETEER_SKIP_DOWNLOAD:-unset}]" >>"$FAKE/log"
[ -z "${FAKE_NPM_FAILS:-}" ] || { echo "npm error code EAI_AGAIN"; echo "npm error request to https://registry.example/three failed"; exit 1; }
mkdir -p node_modules/three && exit 0
EOT
printf '#!/bin/sh\necho "sudo $*" >>"$FAKE/log"\nexec "$@"\n' >"$fake/sudo"
chmod +x "$fake/bin/"* "$fake/sudo"
# Only the ordinary tools beside the fakes: no real sudo, apt-get or dpkg-query can be reached.
mkdir -p "$fake/sys"
for t in bash sh env sed grep wc tr nproc mkdir rm cat head tail dirname basename readlink sort touch cp mv mktemp du cut ls cmp; do
  ln -s "$(command -v "$t")" "$fake/sys/$t"
done
export PATH=$fake/bin:$fake/sys

# run NAME ARGS...: runs tools/NAME from $work/elsewhere with stdin a pipe holding a chat line;
# sets rc, out, err.
run() {
  local name=$1
  shift
  : >"$fake/log"
  mkdir -p "$work/elsewhere"
  set +e
  (cd "$work/elsewhere" && echo "hello Toony" | "$root/tools/$name" "$@" >"$work/out" 2>"$work/err")
  rc=$?
  set -e
  out=$(cat "$work/out")
  err=$(cat "$work/err")
}
# reset STATUS-LINES: the packages dpkg knows, and stale (absent) package lists.
reset() {
  printf '%s\n' "$@" >"$fake/status"
  rm -f "$fake/lists" "$fake/provides"
  unset FAKE_UPDATE_FAILS FAKE_INSTALL_FAILS FAKE_BUILD_FAILS FAKE_UID
  rm -f "$fake/bin/sudo"
}
# Every failure: a non-zero exit and the last line of stderr names the script and what to do.
fails_clearly() {
  [ "$rc" -ne 0 ] || fail "$1: exit 0"
  [ -n "$err" ] || fail "$1: a silent failure"
  tail -1 <<<"$err" | grep -q "^tools/$2: .*$3" || fail "$1: last line: $(tail -1 <<<"$err")"
  grep -q 'toonface ran' <<<"$out" && fail "$1: went on after the failure"
  return 0
}

# 1. Everything installed: no apt at all, quiet, the program runs in the caller's folder.
reset "alpha ii " "beta ii " "gamma ii " "delta ii "
run run fap info x.fap
[ "$rc" -eq 0 ] || fail "all installed: exit $rc: $err"
[ "$out" = "toonface ran in $work/elsewhere with: fap info x.fap" ] || fail "runs in the caller's folder: $out"
grep -q apt-get "$fake/log" && fail "all installed: apt-get was called"
[ -z "$err" ] || fail "all installed, nothing to build: stderr should be empty: $err"

# 2. A package dpkg has never heard of (the bug of the first release: dpkg-query exits 1 and the
#    script died silently), one removed ("rc"), two installed; the lists are stale.
reset "alpha ii " "gamma rc " "delta ii "
run run --help
[ "$rc" -eq 0 ] || fail "missing packages: exit $rc: $err"
grep -q 'toonface ran .* with: --help' <<<"$out" || fail "goes on to the program after installing"
grep -q '^tools/run: installing 2 Debian packages from tools/packages.txt (7 packages in all with their dependencies, about 2048 kB to download, 45.6 MB of disk): beta gamma$' <<<"$err" ||
  fail "says what it installs and how big: $err"
grep -q 'update' "$fake/log" || fail "stale lists: apt-get update first"
grep -q '^apt-get install -y -q --no-install-recommends beta gamma \[' "$fake/log" || fail "installs exactly the missing: $(cat "$fake/log")"
grep -v 'stdin=/dev/null' "$fake/log" | grep >/dev/null apt-get && fail "apt-get must not read the chat's stdin: $(cat "$fake/log")"
grep -- '--print-uris' "$fake/log" | grep >/dev/null sudo && fail "planning needs no root"
ls "$TMPDIR"/toonface-apt.* 2>/dev/null | grep >/dev/null . && fail "a successful install leaves its apt log behind"
grep -v 'frontend=noninteractive' "$fake/log" | grep >/dev/null apt-get && fail "apt-get must be non-interactive"

# 3. The main job with no arguments: the first line says how it runs, then the chat starts.
reset "alpha ii " "beta ii " "gamma ii " "delta ii "
DISPLAY= WAYLAND_DISPLAY= run run
[ "$rc" -eq 0 ] || fail "main job: exit $rc"
head -1 <<<"$err" | grep -q '^tools/run: no display, so the chat with Toony runs headless' || fail "first line: $err"
grep -q 'with: chat$' <<<"$out" || fail "the main job is the chat: $out"

# 4. apt-get install fails: one line with apt's error, and the program does not start.
reset "alpha ii "
touch "$fake/lists"
FAKE_INSTALL_FAILS=1 run run --help
fails_clearly "install fails" run "apt-get install failed: E: Sub-process /usr/bin/dpkg returned an error code (1)"

# 5. The lists cannot be updated (no network).
reset "alpha ii "
FAKE_UPDATE_FAILS=1 run test
fails_clearly "update fails" test "apt-get update failed: E: Failed to fetch .*check the network"

# 6. Not root and no sudo: says what to run as root, and never calls apt-get.
reset "alpha ii " "beta ii "
FAKE_UID=1000 run run --help
fails_clearly "no sudo" run "2 Debian packages missing, and installing needs root.*apt-get install gamma delta"
grep -q apt-get "$fake/log" && fail "no sudo: apt-get was called"

# 7. Not root with sudo: apt-get through sudo, the frontend kept through it.
reset "alpha ii " "beta ii " "gamma ii "
touch "$fake/lists"
cp "$fake/sudo" "$fake/bin/sudo"
FAKE_UID=1000 run run --help
[ "$rc" -eq 0 ] || fail "sudo: exit $rc: $err"
grep -q 'sudo may ask for your password' <<<"$err" && grep -q '^tools/run: installing 1 Debian package from' <<<"$err" ||
  fail "one package, said in the singular: $err"
grep -q '^sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends delta$' "$fake/log" ||
  fail "sudo env DEBIAN_FRONTEND=noninteractive apt-get …: $(cat "$fake/log")"
grep -q 'sudo may ask for your password' <<<"$err" || fail "sudo: says why it asks"

# 8. The build fails: one line after the compiler's message.
reset "alpha ii " "beta ii " "gamma ii " "delta ii "
FAKE_BUILD_FAILS=1 run run --help
fails_clearly "build fails" run "the build failed"
grep -q 'does not compile' <<<"$err" || fail "build fails: the compiler's message is shown"

# 9. tools/run builds only the program; tools/test builds everything and runs ctest.
run run --help
grep -q '^cmake --build --preset release --target toonface' "$fake/log" || fail "tools/run builds only toonface: $(cat "$fake/log")"
run test
[ "$rc" -eq 0 ] || fail "tools/test: exit $rc: $err"
grep -q '^cmake --build --preset release -- ' "$fake/log" || fail "tools/test builds all"
grep -q '^ctest --preset release' "$fake/log" || fail "tools/test runs ctest"
grep -q '^cmake --build --preset wasm -- ' "$fake/log" || fail "tools/test builds the WebAssembly module: $(cat "$fake/log")"
[ "$(grep -n '^cmake --build --preset wasm' "$fake/log" | cut -d: -f1)" -lt "$(grep -n '^ctest' "$fake/log" | cut -d: -f1)" ] || fail "the WebAssembly module is built before the tests that load it"
run run --help
grep -q 'preset wasm' "$fake/log" && fail "tools/run builds the WebAssembly module: $(cat "$fake/log")"

# 9b. tools/web-build builds only the WebAssembly module (configured the first time, as the others)
#     and needs emscripten, which it never installs: without it, one line says what to do.
mkdir -p "$root/build-wasm"
run web-build
[ "$rc" -eq 0 ] || fail "tools/web-build: exit $rc: $err"
grep -q '^cmake --preset wasm$' "$fake/log" || fail "tools/web-build configures the first time: $(cat "$fake/log")"
grep -q '^cmake --build --preset wasm -- ' "$fake/log" || fail "tools/web-build builds the wasm preset: $(cat "$fake/log")"
grep -q '^apt-get' "$fake/log" && fail "tools/web-build installs packages: $(cat "$fake/log")"
grep -q 'built build-wasm/web/toonface_face.js' <<<"$err" || fail "tools/web-build says what it built: $err"
: >"$root/build-wasm/build.ninja"
run web-build extra
fails_clearly "web-build extra" web-build "takes no arguments"
[ "$rc" -eq 2 ] || fail "tools/web-build with an argument is bad usage: exit $rc, not 2"
mv "$fake/bin/emcc" "$fake/emcc.away"
run web-build
fails_clearly "no emscripten" web-build "emscripten is missing .*apt-get install emscripten"
run test
fails_clearly "no emscripten" test "emscripten is missing .*apt-get install emscripten"
mv "$fake/emcc.away" "$fake/bin/emcc"

# 10. The first build says so, with its time, and configures once.
rm "$root/build/build.ninja"
run run --help
grep -q "^tools/run: first build of 'release' in build/ (only toonface): about [0-9]* minutes on [0-9]* cores" <<<"$err" || fail "first build notice: $err"
grep -q '^cmake --preset release$' "$fake/log" || fail "configures the first time"
: >"$root/build/build.ninja"

# 11. tools/test without the shared folder: says where it should be, before installing.
mv "$work/ws/shared" "$work/ws/shared.away"
run test
fails_clearly "no shared" test "the tests need the workspace's shared folder at $work/ws/shared"
mv "$work/ws/shared.away" "$work/ws/shared"
run test --preset nonsense
fails_clearly "bad preset" test "unknown preset 'nonsense'"
[ "$rc" -eq 2 ] || fail "a bad preset is bad usage: exit $rc, not 2"

# 12. Anything unforeseen still ends in a line, never a silent exit 1.
mv "$root/tools/packages.txt" "$root/tools/packages.away"
run run --help
fails_clearly "unforeseen" run "stopped with exit [0-9]* after .* failed"
mv "$root/tools/packages.away" "$root/tools/packages.txt"

# 13. The web parts: tools/run never installs tools/packages-web.txt nor runs npm (the chat needs
#     neither); tools/test installs both lists and runs npm ci in engine/web/page once, skipping it
#     while the installed packages match package-lock.json; a failed npm ci says what to do.
mkdir -p "$root/engine/web/page"
echo '{"lockfileVersion": 3}' >"$root/engine/web/page/package-lock.json"
reset "alpha ii " "beta ii " "gamma ii " "delta ii "
touch "$fake/lists"
run run --help
[ "$rc" -eq 0 ] || fail "web: tools/run: exit $rc: $err"
grep -q 'web1\|^npm' "$fake/log" && fail "tools/run installs the web parts: $(cat "$fake/log")"
# …but tools/run serve does: the web list, npm ci before the program's build (which embeds the
# page), then the WebAssembly module; the program runs with serve
run run serve
[ "$rc" -eq 0 ] || fail "web: tools/run serve: exit $rc: $err"
grep -q '^apt-get install -y -q --no-install-recommends web1 \[' "$fake/log" || fail "tools/run serve installs tools/packages-web.txt: $(cat "$fake/log")"
grep -q '^npm ci ' "$fake/log" || fail "tools/run serve runs npm ci: $(cat "$fake/log")"
[ "$(grep -n '^npm' "$fake/log" | cut -d: -f1)" -lt "$(grep -m1 -n '^cmake --build' "$fake/log" | cut -d: -f1)" ] || fail "serve: npm ci comes before the build"
grep -q '^cmake --build --preset wasm' "$fake/log" || fail "tools/run serve builds the WebAssembly module: $(cat "$fake/log")"
grep -q 'toonface ran in .* with: serve$' "$work/out" || fail "tools/run serve runs serve: $(cat "$work/out")"
reset "alpha ii " "beta ii " "gamma ii " "delta ii "
touch "$fake/lists"
rm -rf "$root/engine/web/page/node_modules"  # as before serve: tools/test's first npm ci next
run test
[ "$rc" -eq 0 ] || fail "web: tools/test: exit $rc: $err"
grep -q '^apt-get install -y -q --no-install-recommends web1 \[' "$fake/log" || fail "tools/test installs tools/packages-web.txt: $(cat "$fake/log")"
grep -q 'from tools/packages.txt and tools/packages-web.txt' <<<"$err" || fail "names both lists: $err"
grep -q "^npm ci --ignore-scripts --no-audit --no-fund \[in $root/engine/web/page\] \[skip=1\]" "$fake/log" || fail "tools/test runs npm ci in engine/web/page: $(cat "$fake/log")"
grep -q '^tools/test: installing the web player.s npm packages' <<<"$err" || fail "npm ci is announced: $err"
[ "$(grep -n '^npm' "$fake/log" | cut -d: -f1)" -lt "$(grep -m1 -n '^cmake --build' "$fake/log" | cut -d: -f1)" ] || fail "npm ci comes before the build (which embeds the player)"
run test
grep -q '^npm' "$fake/log" && fail "npm ci again although the lock has not changed"
[ "$rc" -eq 0 ] || fail "web: second tools/test: exit $rc"
echo '{"lockfileVersion": 3, "changed": 1}' >"$root/engine/web/page/package-lock.json"
FAKE_NPM_FAILS=1 run test
fails_clearly "npm ci fails" test "npm ci failed: npm error code EAI_AGAIN; the first time needs the npm registry"
mv "$fake/bin/npm" "$fake/npm.away"
run test
fails_clearly "no npm" test "npm is missing .*apt-get install npm"
mv "$fake/npm.away" "$fake/bin/npm"
run test
[ "$rc" -eq 0 ] && grep -q '^npm ci' "$fake/log" || fail "a changed lock: npm ci again: $(cat "$fake/log")"
# A package that an installed one provides is there (NodeSource's nodejs provides npm and
# conflicts with Debian's): nothing to install.
reset "alpha ii " "beta ii " "gamma ii " "delta ii "
printf 'ii |nodejs-dev, web1 (= 1.0)\nrc |gone\n' >"$fake/provides"
run test
[ "$rc" -eq 0 ] || fail "provided: exit $rc: $err"
grep -q '^apt-get' "$fake/log" && fail "a provided package is installed again: $(cat "$fake/log")"

echo "tools install: all passed"
