# Shared by tools/run and tools/test: install what is missing, configure once, build incrementally.
# Every way out of here but success prints one line saying what failed and what to do.
# SPDX-License-Identifier: GPL-3.0-or-later
set -eEuo pipefail
shopt -s inherit_errexit

toon_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
toon_me=tools/$(basename "$0")

toon_said=
toon_say() { printf '%s: %s\n' "$toon_me" "$*" >&2; }
toon_fail() {
  toon_say "$*"
  toon_said=1
  exit 1
}
# Bad usage: one line and exit 2, as toonface's own commands do.
toon_usage() {
  toon_say "$*"
  toon_said=1
  exit 2
}
# A command that fails where no check of ours expected it still says so, with the place: the ERR
# trap notes the last failing command (functions included, by set -E), the EXIT trap reports it
# when the script ends non-zero without having said why. (exec replaces the shell, so toonface's
# own exit codes pass through untouched.)
toon_failed_at=
trap 'toon_failed_at="\"$BASH_COMMAND\" at ${BASH_SOURCE[0]##*/}:$LINENO"' ERR
trap 'toon_rc=$?; if [ "$toon_rc" -ne 0 ] && [ -z "$toon_said" ]; then
  toon_say "stopped with exit $toon_rc${toon_failed_at:+ after $toon_failed_at failed}; please report it"; fi' EXIT

# The package lists to install from: tools/packages.txt, and what a script adds (tools/test adds
# tools/packages-web.txt).
toon_package_lists=(tools/packages.txt)

# The packages of the lists, one a line.
toon_wanted_packages() {
  local list
  for list in "${toon_package_lists[@]}"; do
    sed -e 's/#.*//' -e 's/[[:space:]]//g' -e '/^$/d' "$toon_root/$list"
  done
}

# The wanted packages dpkg does not list as installed ("ii"), one a line. dpkg-query exits 1 for
# a package it has never heard of: that package is missing, not an error.
toon_missing_packages() {
  local p status wanted provided
  wanted=$(toon_wanted_packages)
  provided=$(toon_provided_packages)
  for p in $wanted; do
    status=$(dpkg-query -W -f='${db:Status-Abbrev}' "$p" 2>/dev/null) || status=
    [ "${status:0:2}" = ii ] || grep -qx -- "$p" <<<"$provided" || echo "$p"
  done
}

# The names that installed packages provide, one a line: a wanted package another one provides is
# there (NodeSource's nodejs provides npm, and conflicts with Debian's).
toon_provided_packages() {
  dpkg-query -W -f='${db:Status-Abbrev}|${Provides}\n' 2>/dev/null | sed -n 's/^ii *|//p' |
    tr ',' '\n' | sed -e 's/(.*)//' -e 's/[[:space:]]//g' -e '/^$/d' || true
}

# toon_apt ARGS...: apt-get as root (through sudo when not root), never interactive and never
# reading the standard input that the chat reads afterwards.
toon_apt() {
  if [ "$(id -u)" = 0 ]; then
    DEBIAN_FRONTEND=noninteractive apt-get "$@" </dev/null
  else
    sudo env DEBIAN_FRONTEND=noninteractive apt-get "$@" </dev/null
  fi
}

# toon_apt_plan PACKAGES...: prints apt's own summary of installing them ("N newly installed",
# "Need to get", "additional disk space") without installing anything (--print-uris only plans,
# and needs no root); fails, with apt's error on stderr, when apt cannot plan it (a package it
# does not know, empty package lists).
toon_apt_plan() {
  local out status=0
  out=$(DEBIAN_FRONTEND=noninteractive apt-get install --print-uris --no-install-recommends "$@" \
    </dev/null 2>&1) || status=$?
  if [ "$status" -eq 0 ] && ! grep -q '^E: ' <<<"$out"; then
    echo "$out"
    return 0
  fi
  { grep '^E: ' <<<"$out" || echo "$out"; } | head -1 >&2
  return 1
}

# toon_install_missing: installs the wanted packages that are missing; does nothing, quickly,
# when all are there. Says first how many and how big.
toon_install_missing() {
  local missing count plan summary
  missing=$(toon_missing_packages | tr '\n' ' ')
  missing=${missing% }
  [ -n "$missing" ] || return 0
  count=$(wc -w <<<"$missing")
  local packages="$count Debian packages"
  [ "$count" -ne 1 ] || packages="1 Debian package"
  if [ "$(id -u)" != 0 ] && ! command -v sudo >/dev/null 2>&1; then
    toon_fail "$packages missing, and installing needs root; run as root, or install sudo, or as root: apt-get install $missing"
  fi
  if [ "$(id -u)" != 0 ]; then
    toon_say "installing $packages needs root: sudo may ask for your password"
  fi
  # apt's output goes to a file of this run's own (never a fixed name in /tmp that another user,
  # or a link, could hold), kept only where something failed.
  toon_apt_log=$(mktemp "${TMPDIR:-/tmp}/toonface-apt.XXXXXX") ||
    toon_fail "cannot make a temporary file in ${TMPDIR:-/tmp}; set TMPDIR to a writable folder"
  # Fresh machines (and containers) often have empty or stale package lists: update once when
  # apt cannot plan the install.
  if ! plan=$(toon_apt_plan $missing 2>/dev/null); then
    toon_say "updating the package lists (apt-get update)"
    toon_apt update -q >"$toon_apt_log" 2>&1 ||
      toon_fail "apt-get update failed: $(toon_last_error "$toon_apt_log"); check the network and /etc/apt/sources.list, then run $toon_me again (the whole log is $toon_apt_log)"
    plan=$(toon_apt_plan $missing 2>"$toon_apt_log") ||
      toon_fail "apt cannot install the packages: $(toon_last_error "$toon_apt_log"); ${toon_package_lists[*]} name Debian 12 (bookworm) packages"
  fi
  summary=$(toon_plan_summary "$plan")
  local lists="${toon_package_lists[*]}"
  toon_say "installing $packages from ${lists// / and }${summary:+ ($summary)}: $missing"
  toon_apt install -y -q --no-install-recommends $missing >"$toon_apt_log" 2>&1 ||
    toon_fail "apt-get install failed: $(toon_last_error "$toon_apt_log"); the whole log is $toon_apt_log"
  rm -f "$toon_apt_log"
  toon_say "installed; apt-get clean frees the downloaded archives ($(du -sh /var/cache/apt/archives 2>/dev/null | cut -f1))"
}


# toon_npm_ci: installs engine/web/page's npm packages as its package-lock.json pins them (three.js
# for the .html take's player, the web tests' glTF-Validator and puppeteer-core), once: a copy of
# the lock beside them says what is installed, so later runs, offline too, skip it.
toon_npm_ci() {
  local page=$toon_root/engine/web/page log
  [ -f "$page/package-lock.json" ] || return 0
  if [ -f "$page/node_modules/.toon-lock.json" ] &&
    cmp -s "$page/package-lock.json" "$page/node_modules/.toon-lock.json"; then
    return 0
  fi
  command -v npm >/dev/null 2>&1 ||
    toon_fail "npm is missing (tools/packages-web.txt names it); install it: apt-get install npm"
  toon_say "installing the web player's npm packages (npm ci in engine/web/page, pinned by package-lock.json)"
  log=$(mktemp "${TMPDIR:-/tmp}/toonface-npm.XXXXXX") ||
    toon_fail "cannot make a temporary file in ${TMPDIR:-/tmp}; set TMPDIR to a writable folder"
  (cd "$page" && PUPPETEER_SKIP_DOWNLOAD=1 npm ci --ignore-scripts --no-audit --no-fund) \
    </dev/null >"$log" 2>&1 ||
    toon_fail "npm ci failed: $(grep -m1 'npm \(ERR!\|error\)' "$log" || tail -1 "$log"); the first time needs the npm registry (check the network); the whole log is $log"
  cp "$page/package-lock.json" "$page/node_modules/.toon-lock.json"
  rm -f "$log"
}

# toon_last_error LOG: the last line of apt's log that says what went wrong.
toon_last_error() {
  local line
  line=$(grep '^E: \|^W: \|[Ee]rror' "$1" 2>/dev/null | tail -1) || true
  [ -n "$line" ] || line=$(grep -v '^[[:space:]]*$' "$1" 2>/dev/null | tail -1) || true
  echo "${line:-no output}"
}

# toon_plan_summary APT_OUTPUT: "342 packages in all with their dependencies, about 281 MB to
# download, 1107 MB of disk" (the download counts the archives not already in apt's cache).
toon_plan_summary() {
  local newly download disk
  newly=$(sed -n 's/^.* \([0-9]\+\) newly installed.*$/\1/p' <<<"$1" | head -1)
  download=$(sed -n 's/^Need to get \([^ ]* [kMG]\?B\).*$/\1/p' <<<"$1" | head -1)
  disk=$(sed -n 's/^After this operation, \([^ ]* [kMG]\?B\) of additional.*$/\1/p' <<<"$1" | head -1)
  local parts=()
  [ -n "$newly" ] && parts+=("$newly packages in all with their dependencies")
  [ -n "$download" ] && [ "${download%% *}" != 0 ] && parts+=("about $download to download")
  [ -n "$disk" ] && parts+=("$disk of disk")
  local IFS=,
  echo "${parts[*]}" | sed 's/,/, /g'
}

# toon_build PRESET [TARGET]: configures the preset's build folder the first time, then builds
# what changed (everything, or TARGET and what it needs). The caller's working directory is kept.
toon_build() {
  local preset=$1 target=${2:-} dir here=$PWD status=0
  case "$preset" in
    release) dir=build ;;
    *) dir=build-$preset ;;
  esac
  cd "$toon_root"
  if [ ! -f "$dir/build.ninja" ]; then
    toon_say "first build of '$preset' in $dir/${target:+ (only $target)}: about $(toon_build_minutes "$preset" "$target") minutes on $(nproc) cores; later runs rebuild only what changed"
    mkdir -p "$dir"
    cmake --preset "$preset" >"$dir/configure.log" 2>&1 ||
      toon_fail "cmake could not configure the build: $(grep -m1 -A3 'CMake Error' "$dir/configure.log" | tail -n +2 | tr -s ' \n' ' ')(the whole log: $dir/configure.log)"
  fi
  # ninja's progress goes through line by line as it comes, also into a pipe; "no work to do" is
  # dropped so that a run with nothing to build prints only the program's own output.
  cmake --build --preset "$preset" ${target:+--target "$target"} -- -j"$(nproc)" 2>&1 |
    { grep --line-buffered -v '^ninja: no work to do\.$' || true; } >&2 || status=$?
  [ "$status" -eq 0 ] ||
    toon_fail "the build failed (the compiler's message is above); after a change of compiler or packages, remove $dir/ and run $toon_me again"
  cd "$here"
}

# toon_build_wasm: the page's WebAssembly module (preset wasm, Debian's emscripten) into
# build-wasm/web/, configured once and built incrementally like the others. The presets give emcc
# NODE_PATH=/usr/share/nodejs, where Debian's emscripten finds its node packages when the node on
# PATH is not Debian's (NodeSource's).
toon_build_wasm() {
  command -v emcc >/dev/null 2>&1 ||
    toon_fail "emscripten is missing (tools/packages-web.txt names it; the WebAssembly module needs it): install it: apt-get install emscripten, or run tools/test, which does"
  toon_build wasm
}

# Measured on a 2-core machine of the kind CI uses (README, "What the first run costs"): toonface
# alone 2.5 minutes idle and 7 with the other core busy, the whole release build with the tests
# 4 to 10, the sanitizer build 10 to 25, the WebAssembly module about 3 (2.7 with the other core
# busy). The estimate says the middle of each.
toon_build_minutes() {
  local minutes
  case "$1:${2:+t}" in
    release:t) minutes=4 ;;
    asan:*) minutes=15 ;;
    wasm:*) minutes=3 ;;
    *) minutes=6 ;;
  esac
  # Scaled for the cores there are (the numbers above are for 2).
  echo $(((minutes * 2 + $(nproc) - 1) / $(nproc)))
}
