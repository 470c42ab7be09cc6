#!/usr/bin/env bash
# GPU evidence in one command: scripts/gpu-evidence.sh OUTDIR [--quick] [--no-build]
# Builds Release into <repo>/build-release ($MFEM_BUILD_DIR overrides; --no-build reuses it), runs
# the GL test labels (gl, sim_gpu, render, app) into OUTDIR/tests.txt, then measures on whatever GL
# device the headless EGL context finds (`meshless-bench gpu`: REPORT.md + CSV in OUTDIR, naming
# the GL vendor, renderer and driver). On a GPU without a display EGL's device platform is used
# (MFEM_EGL_PLATFORM=device forces it; surfaceless = Mesa's llvmpipe). Progress goes to stderr.
# Budget: under 8 minutes on one GPU machine with 16 cores; --quick (the same code, smaller sizes)
# under 2 minutes on llvmpipe. Exits non-zero when the build or the measurement fails; failed GL
# tests are recorded in the report, not fatal. Without --quick it also writes substeps.md (meshless-bench
# substeps on the GPU backend), stabilization.md (the stabilisation's cost per substep) and resolution.md (the
# resolution sweep's cost columns).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="" quick="" build=1
for arg in "$@"; do
  case "$arg" in
    --quick) quick="--quick" ;;
    --no-build) build=0 ;;
    -*) echo "usage: scripts/gpu-evidence.sh OUTDIR [--quick] [--no-build]" >&2; exit 2 ;;
    *) out="$arg" ;;
  esac
done
[ -n "$out" ] || { echo "usage: scripts/gpu-evidence.sh OUTDIR [--quick] [--no-build]" >&2; exit 2; }
mkdir -p "$out"
out="$(cd "$out" && pwd)"
dir="${MFEM_BUILD_DIR:-$root/build-release}"
start=$SECONDS
if [ "$build" = 1 ]; then
  echo "[gpu-evidence] building Release into $dir" >&2
  bash "$root/scripts/install-deps.sh" >&2
  cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=Release >&2
  cmake --build "$dir" -j"$(nproc)" --target meshless-bench mfem_gl_tests mfem_sim_gpu_tests mfem_render_tests \
    mfem_app_tests >&2
fi
echo "[gpu-evidence] GL tests ($((SECONDS - start)) s)" >&2
ctest --test-dir "$dir" -j"$(nproc)" --timeout 300 -L '^(gl|sim_gpu|render|app)$' > "$out/tests.txt" 2>&1 || \
  echo "[gpu-evidence] some GL tests failed: see $out/tests.txt" >&2
tail -n 3 "$out/tests.txt" >&2
echo "[gpu-evidence] measuring ($((SECONDS - start)) s)" >&2
"$dir/bin/meshless-bench" gpu "$out" $quick --tests "$out/tests.txt"
if [ -z "$quick" ]; then
  echo "[gpu-evidence] substeps, stabilisation and resolution cost ($((SECONDS - start)) s)" >&2
  "$dir/bin/meshless-bench" substeps --backends gpu --frames 60 > "$out/substeps.md" || \
    echo "[gpu-evidence] meshless-bench substeps failed" >&2
  "$dir/bin/meshless-bench" stabilization --repeats 3 > "$out/stabilization.md" || \
    echo "[gpu-evidence] meshless-bench stabilization failed" >&2
  "$dir/bin/meshless-bench" resolution "$out/resolution" --cost-only --cases liver,raptor \
    --points 0,500,1000,2000,4000,8000 > "$out/resolution.md" || echo "[gpu-evidence] resolution cost failed" >&2
fi
echo "[gpu-evidence] done in $((SECONDS - start)) s: $out/REPORT.md" >&2
