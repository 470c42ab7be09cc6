#!/usr/bin/env bash
# Builds the viewer alone (not the tests, the bench or the tools) and opens it on the bundled liver scene (works from any directory).
# Extra arguments go to the program (e.g. a scene or mesh file). Without a display it runs headless.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(bash "$root/scripts/build.sh" meshless-fem)"
args=("$@")
[ ${#args[@]} -eq 0 ] && args=("$root/data/scenes/liver.json")
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
  echo "meshless-fem: no display found, running 120 frames headless (screenshot: liver.png)"
  exec "$build/bin/meshless-fem" --headless --frames 120 --screenshot liver.png "${args[@]}"
fi
exec "$build/bin/meshless-fem" "${args[@]}"
