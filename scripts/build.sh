#!/usr/bin/env bash
# Configures and builds Marionette into ./build (or $BUILD_DIR), Release unless told otherwise.
# Arguments are added to the cmake configure line, after $MARIONETTE_CMAKE_ARGS, e.g.
#   bash scripts/build.sh -DCMAKE_BUILD_TYPE=Debug -DMARIONETTE_BUILD_BENCH=OFF
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
read -r -a env_args <<<"${MARIONETTE_CMAKE_ARGS:-}"

cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "${env_args[@]}" "$@"
cmake --build "$build_dir" -j"$(nproc)"
