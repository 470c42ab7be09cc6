#!/usr/bin/env bash
# Installs what the viewer needs, builds the viewer alone and opens it on the bundled liver scene
# (works from any directory). Extra arguments go to the program (e.g. a scene or mesh file).
# Without a display it runs headless.
# Its build dir is <build>-viewer, not the test suite's <build>: no tests (so no GoogleTest), -O2
# without -g, and a unity build (each library's .cpp files compiled in batches of 8), which together
# take about 40 % of the compile time of the suite's RelWithDebInfo. A unity build breaks when two
# .cpp files of one library define the same file-local name: rename one (test.sh does not build this).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh" viewer
build="${MFEM_BUILD_DIR:-$root/build}-viewer"
cmake -S "$root" -B "$build" -DMFEM_BUILD_TESTS=OFF -DCMAKE_UNITY_BUILD=ON \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG"
cmake --build "$build" -j"$(nproc)" --target meshless-fem
args=("$@")
[ ${#args[@]} -eq 0 ] && args=("$root/data/scenes/liver.json")
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
  echo "meshless-fem: no display found, running 120 frames headless (screenshot: liver.png)"
  exec "$build/bin/meshless-fem" --headless --frames 120 --screenshot liver.png "${args[@]}"
fi
exec "$build/bin/meshless-fem" "${args[@]}"
