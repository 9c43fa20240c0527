# Shared by tools/run and tools/test: install what is missing, configure once, build incrementally.
# SPDX-License-Identifier: GPL-3.0-or-later
set -euo pipefail

toon_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)

toon_say() { printf '%s: %s\n' "$(basename "$0")" "$*" >&2; }

# Installs the packages of tools/packages.txt that dpkg does not list as installed; does nothing,
# quickly, when all are there.
toon_install_missing() {
  local wanted missing
  wanted=$(sed -e 's/#.*//' -e '/^[[:space:]]*$/d' "$toon_root/tools/packages.txt")
  # shellcheck disable=SC2086
  missing=$(dpkg-query -W -f='${Package} ${db:Status-Abbrev}\n' $wanted 2>/dev/null |
    awk '$2 != "ii" {print $1}')
  # Packages dpkg has never heard of are missing too.
  for p in $wanted; do
    dpkg-query -W -f='${db:Status-Abbrev}' "$p" >/dev/null 2>&1 || missing="$missing $p"
  done
  missing=$(echo $missing | tr ' ' '\n' | sort -u | tr '\n' ' ')
  [ -z "${missing// /}" ] && return 0
  toon_say "installing Debian packages: $missing"
  local sudo=()
  if [ "$(id -u)" != 0 ]; then
    command -v sudo >/dev/null || { toon_say "need root or sudo to install: $missing"; exit 1; }
    sudo=(sudo)
  fi
  export DEBIAN_FRONTEND=noninteractive
  # shellcheck disable=SC2086
  if ! "${sudo[@]}" apt-get install -y --no-install-recommends $missing >&2; then
    "${sudo[@]}" apt-get update >&2
    # shellcheck disable=SC2086
    "${sudo[@]}" apt-get install -y --no-install-recommends $missing >&2
  fi
}

# toon_build PRESET: configures the preset's build folder the first time, then builds what changed.
toon_build() {
  local preset=$1 dir
  case "$preset" in
    release) dir=build ;;
    *) dir=build-$preset ;;
  esac
  cd "$toon_root"
  if [ ! -f "$dir/build.ninja" ]; then
    cmake --preset "$preset" >&2
  fi
  # Quiet when there is nothing to do, so tools/run's output is the program's own.
  local status=0
  cmake --build --preset "$preset" -- -j"$(nproc)" 2>&1 |
    { grep -v '^ninja: no work to do\.$' || true; } >&2 || status=$?
  [ "$status" -eq 0 ] || { toon_say "the build failed"; exit 1; }
}
