#!/usr/bin/env bash
# Set up and run Tamarin on the default workspace: a window when $DISPLAY is set, otherwise a
# headless replay that writes the images and prints their paths.
set -euo pipefail
cd "$(dirname "$0")"
source .ci/setup.sh
tamarin_install_missing
tamarin_build tamarin_runtime
workspace="${1:-workspaces/gallery}"
if [ -n "${DISPLAY:-}" ]; then
  exec ./build/tamarin run "$workspace"
else
  exec ./build/tamarin replay "$workspace"
fi
