#!/usr/bin/env bash
# GPU numbers on a machine with a hardware GPU and no display server: the skinning shader
# (shaders/skin.vert) over 1M vertices on 200 bones (4 influences each) by LBS and DQS, in
# Mvert/s (items_per_second), the bones' upload each frame (BM_GpuBoneUpload: 200 bones' rows
# and dual quaternions, 16 KB) and reading the skinned vertices back (BM_GpuReadback: 24 MB),
# plus the default character and the dense rig. OpenGL comes from a headless EGL context (the
# first EGL device, libEGL opened at run time), so no X server or Xvfb is needed; no test
# depends on this script. docs/PERFORMANCE.md, "GPU skinning on a hardware GPU".
#
#   bash scripts/gpu_bench.sh [BUILD_DIR]
#
# BUILD_DIR (default: build) must hold bench/gpu_skinning_bench; it is built when missing
# (needs the packages of scripts/setup.sh). Extra Google Benchmark flags: GPU_BENCH_FLAGS.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
bench="$build/bench/gpu_skinning_bench"
if [[ ! -x "$bench" ]]; then
  echo "gpu_bench: $bench is missing; building it" >&2
  BUILD_DIR="$build" bash "$root/scripts/build.sh" \
    -DMARIONETTE_BUILD_APP=ON -DMARIONETTE_BUILD_BENCH=ON
fi
if command -v nvidia-smi >/dev/null 2>&1; then
  nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader || true
fi
# shellcheck disable=SC2086  # GPU_BENCH_FLAGS is a list of flags
exec "$bench" --egl --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_counters_tabular=true ${GPU_BENCH_FLAGS:-}
