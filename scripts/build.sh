#!/usr/bin/env bash
# Configures and builds meshless-fem into $MFEM_BUILD_DIR (default: <repo>/build). Prints the build dir.
# Arguments name the targets to build (default: all, i.e. the viewer, the tools, the bench and the tests).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh" >&2
build="${MFEM_BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo >&2
if [ $# -gt 0 ]; then
  cmake --build "$build" -j"$(nproc)" --target "$@" >&2
else
  cmake --build "$build" -j"$(nproc)" >&2
fi
echo "$build"
