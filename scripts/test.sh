#!/usr/bin/env bash
# Builds meshless-fem and runs the whole test suite (works from any directory).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(bash "$root/scripts/build.sh")"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 900 "$@"
