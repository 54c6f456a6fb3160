#!/usr/bin/env bash
# Set up, build and run the whole test suite (labels unit, gl, golden, fuzz, soak; never bench).
# Window tests run under a private Xvfb, started here and stopped by its PID.
set -euo pipefail
cd "$(dirname "$0")"
source .ci/setup.sh
tamarin_install_missing
tamarin_build
tamarin_unpack_samples

xvfb_pid=""
cleanup() { [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null || true; }
trap cleanup EXIT
if [ -z "${DISPLAY:-}" ] && command -v Xvfb >/dev/null; then
  for n in $(seq 90 120); do
    [ -e "/tmp/.X11-unix/X$n" ] || [ -e "/tmp/.X$n-lock" ] && continue
    Xvfb ":$n" -screen 0 1280x1024x24 -nolisten tcp >/dev/null 2>&1 &
    xvfb_pid=$!
    for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X$n" ] && break; sleep 0.1; done
    export DISPLAY=":$n"
    break
  done
fi
ctest --test-dir build --output-on-failure -j "$(nproc)" -LE bench "$@"
