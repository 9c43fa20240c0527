#!/usr/bin/env bash
# SIGTERM, SIGINT and SIGHUP while a take is saved, for every kind of save: nothing is left beside
# the target (no TARGET.tmp-XXXXXX file, no .NAME.tmp-XXXXXX folder), the target is as it was
# (the old take, or none), and toonface ends by the signal (exit status 128 + the signal).
# A save is held while its temporary is there by a preloaded fsync that waits (hold_fsync.cpp;
# TOON_HOLD_MATCH picks the temporary held); the video by a stand-in ffmpeg that never reads.
# usage: signals.sh TOONFACE HOLD_FSYNC_SO SAMPLES_DIR
set -euo pipefail
toonface=$(realpath "$1")
hold=$(realpath "$2")
samples=$(realpath "$3")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Every case runs, and each failure is named; the script fails at the end if any did.
failed=0
fail() {
  echo "FAIL: $*" >&2
  failed=1
}

text="Hello there. I am Pip, and this is a long take, said slowly so that the save takes a while.
It goes on for a few sentences more, as a chat's turn might: the words, the face, the sound."

# The names and checksums of everything at PATH (a file, or a folder's files): what must not change.
snapshot() {
  if [ -d "$1" ]; then
    (cd "$1" && find . -print0 | sort -z | xargs -0 md5sum 2>/dev/null || true)
    (cd "$1" && find . | sort)
  elif [ -e "$1" ]; then
    md5sum <"$1"
  else
    echo "none"
  fi
}

# killed SIG DIR TARGET PATTERN MATCH CMD...: runs CMD (in DIR) with saves whose temporary's path
# holds MATCH held, waits (60 s at most) until a name matching PATTERN (a glob in DIR) is there,
# sends SIG, and checks the exit status, that no temporary is left in DIR and that TARGET is as it
# was. (python3 gives the job the default SIGINT that a shell's & takes away.)
killed() {
  local sig=$1 dir=$2 target=$3 pattern=$4 match=$5
  shift 5
  local what="$2 … $(basename "$target")"
  local before
  before=$(snapshot "$target")
  env -C "$dir" LD_PRELOAD="$hold" TOON_HOLD_MATCH="$match" python3 -c 'import os, signal, sys
for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
    signal.signal(s, signal.SIG_DFL)
os.execv(sys.argv[1], sys.argv[1:])' "$@" >"$work/out" 2>"$work/err" &
  local pid=$!  # env, then python, then toonface: the same process
  local seen=
  for _ in $(seq 600); do
    if compgen -G "$dir/$pattern" >/dev/null && { [ -z "${WAIT_CHILD:-}" ] || pgrep -P "$pid" >/dev/null; }; then
      seen=1
      break
    fi
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  if [ -z "$seen" ]; then
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
    fail "SIG$sig during $what: no $pattern appeared in 60 s (or it ended first): $(head -c 300 "$work/err")"
    find "$dir" -name '*.tmp-*' -prune -exec rm -rf {} +
    return
  fi
  local kids
  kids=$(pgrep -P "$pid" || true)
  kill -"$sig" "$pid"
  set +e
  wait "$pid" 2>/dev/null  # (quiet: the shell would report the signal)
  local rc=$?
  set -e
  local want=$((128 + $(kill -l "$sig")))
  [ "$rc" -eq "$want" ] || fail "SIG$sig during $what: exit status $rc, not $want: $(head -c 300 "$work/err")"
  local left
  left=$(find "$dir" -name '*.tmp-*' -prune)
  [ -z "$left" ] || fail "SIG$sig during $what: left $left"
  [ "$(snapshot "$target")" = "$before" ] || fail "SIG$sig during $what: $target was changed"
  for k in $kids; do
    if kill -0 "$k" 2>/dev/null; then
      fail "SIG$sig during $what: its child $k ($(ps -o args= -p "$k")) outlived it"
      kill -KILL "$k" 2>/dev/null || true
    fi
  done
  find "$dir" -name '*.tmp-*' -prune -exec rm -rf {} +
}

samples_fap="$samples/xface_joy.fap"
signals=(TERM INT HUP)

# Each file a take is written as: the old file there for TERM and INT, none for HUP. (.html needs
# the web player built in, which tools/test does; a build without it says so and is passed over.)
exts="wav glb fap tsv"
if "$toonface" say "Hi." --out "$work/probe.html" 2>"$work/probe.err" >/dev/null; then
  exts="html $exts"
else
  grep >/dev/null 'built without the web player' "$work/probe.err" || fail "say to .html: $(cat "$work/probe.err")"
  echo "signals: .html passed over: $(cat "$work/probe.err")"
fi
for ext in $exts; do
  for sig in "${signals[@]}"; do
    d="$work/$ext-$sig"
    mkdir -p "$d"
    [ "$sig" = HUP ] || echo "the old take" >"$d/take.$ext"
    killed "$sig" "$d" "$d/take.$ext" "take.$ext.tmp-*" ".$ext.tmp-" \
      "$toonface" say "$text" --out take.$ext
  done
done

# The sound beside mouth cues (held while the .wav beside the .tsv is saved).
d="$work/cues-wav"
mkdir -p "$d"
echo "the old sound" >"$d/take.wav"
killed TERM "$d" "$d/take.wav" "take.wav.tmp-*" ".wav.tmp-" "$toonface" say "$text" --out take.tsv

# A picture, an expression file from a .fap.
d="$work/shot"
mkdir -p "$d"
echo "the old picture" >"$d/shot.png"
for sig in "${signals[@]}"; do
  killed "$sig" "$d" "$d/shot.png" "shot.png.tmp-*" ".png.tmp-" \
    "$toonface" shot --size 64x48 -o shot.png
done
d="$work/expr"
mkdir -p "$d"
echo "the old lines" >"$d/joy.expr"
killed INT "$d" "$d/joy.expr" "joy.expr.tmp-*" ".expr.tmp-" \
  "$toonface" fap convert "$samples_fap" joy.expr

# A play into a folder over an older take (TERM, INT), and into none (HUP): held at its first
# frame, inside the fresh folder beside the target.
for sig in "${signals[@]}"; do
  d="$work/frames-$sig"
  mkdir -p "$d"
  if [ "$sig" != HUP ]; then
    "$toonface" play "$samples_fap" --size 32x24 --out "$d/frames/" >/dev/null
  fi
  killed "$sig" "$d" "$d/frames" ".frames.tmp-*" ".png.tmp-" \
    "$toonface" play "$samples_fap" --size 32x24 --out frames/
done

# A video: a stand-in ffmpeg that never reads its frames holds the render; the signal kills and
# reaps it, removes the private folder (the WAV and the part with it) and ends toonface.
mkdir -p "$work/fake"
printf '#!/bin/sh\nexec sleep 60\n' >"$work/fake/ffmpeg"
chmod +x "$work/fake/ffmpeg"
for sig in "${signals[@]}"; do
  d="$work/video-$sig"
  mkdir -p "$d"
  [ "$sig" = HUP ] || echo "the old take" >"$d/take.mp4"
  PATH="$work/fake:$PATH" WAIT_CHILD=1 killed "$sig" "$d" "$d/take.mp4" ".take.mp4.tmp-*/audio.wav" \
    "no-such-hold" "$toonface" say "$text" --size 64x48 --out take.mp4
done
[ "$failed" -eq 0 ] || exit 1
echo "signals: ok"
