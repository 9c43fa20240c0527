#!/usr/bin/env bash
# Sound through a real RtAudio stream: starts a private PulseAudio daemon with a null sink, then runs
# the device test against it (the clock must advance with the audio), then stops the daemon.
# usage: audio.sh TOON_TESTS
set -euo pipefail
tests=$(realpath "$1")
command -v pulseaudio >/dev/null || { echo "FAIL: pulseaudio is not installed (tools/test installs it)" >&2; exit 1; }
export XDG_RUNTIME_DIR=$(mktemp -d)
chmod 700 "$XDG_RUNTIME_DIR"
export HOME=$XDG_RUNTIME_DIR  # pulseaudio keeps its cookie and state here
cleanup() { pulseaudio --kill 2>/dev/null || true; rm -rf "$XDG_RUNTIME_DIR"; }
trap cleanup EXIT
pulseaudio -n --daemonize=yes --exit-idle-time=-1 --log-target=stderr --log-level=error \
  --load="module-null-sink sink_name=toon_null" --load=module-native-protocol-unix 2>/dev/null
for _ in $(seq 50); do [ -S "$XDG_RUNTIME_DIR/pulse/native" ] && break; sleep 0.1; done
[ -S "$XDG_RUNTIME_DIR/pulse/native" ] || { echo "FAIL: pulseaudio did not start" >&2; exit 1; }
"$tests" --no-skip -tc="audio device*"
