#!/usr/bin/env bash
# Installs the Debian 12 packages Marionette needs to build, test and run, then the Khronos glTF
# validator (scripts/gltf_validator, pinned by its package-lock.json) that some tests run. Does
# nothing (not even apt-get update) when everything is already installed. Uses sudo when not run as
# root. Without network the validator install only warns: the tests that need it skip.
set -euo pipefail

packages=(
  build-essential cmake pkg-config                           # toolchain
  libeigen3-dev nlohmann-json3-dev libtinygltf-dev           # core
  libassimp-dev                                              # FBX import (core/io/fbx_scene.h)
  libglfw3-dev libglm-dev libgl-dev                          # editor window
  libimgui-dev libstb-dev python3-glad                       # Dear ImGui, glad generator
  libcli11-dev                                               # command line (app/cli)
  libgtest-dev libgmock-dev libbenchmark-dev                 # tests, benchmarks
  xvfb xauth libgl1-mesa-dri xdotool imagemagick             # GL and end-to-end tests (Xvfb + Mesa)
  clang-format                                               # formatting check
  clang libclang-rt-14-dev                                   # libFuzzer + sanitizers (tests/fuzz)
  python3-numpy                                              # reads eval --format npz in a test
  libegl1                                                    # headless EGL for scripts/gpu_bench.sh
)
# Node.js runs the glTF validator. Debian's nodejs and npm only where there is no node or npm at
# all: a Node.js from elsewhere (NodeSource, for one) ships its own npm and conflicts with Debian's.
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)

validator_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/gltf_validator"

install_debian_packages() {
  if ! command -v dpkg-query >/dev/null 2>&1; then
    echo "setup: not a Debian system; install the equivalents of: ${packages[*]}" >&2
    return 0
  fi

  # One dpkg-query for all: it prints "name status" for every package it knows of.
  installed="$(dpkg-query -W -f='${Package} ${Status}\n' "${packages[@]}" 2>/dev/null || true)"
  missing=()
  for package in "${packages[@]}"; do
    grep -qx "$package install ok installed" <<<"$installed" || missing+=("$package")
  done
  if ((${#missing[@]} == 0)); then return 0; fi

  sudo=()
  if [[ "$(id -u)" -ne 0 ]]; then
    if ! command -v sudo >/dev/null 2>&1; then
      echo "setup: need root (or sudo) to install: ${missing[*]}" >&2
      exit 1
    fi
    sudo=(sudo)
  fi

  echo "setup: installing ${missing[*]}"
  "${sudo[@]}" apt-get update
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y --no-install-recommends "${missing[@]}"
}

# npm ci into scripts/gltf_validator/node_modules, unless that already holds the locked install
# (npm writes node_modules/.package-lock.json; a newer package-lock.json means the pin moved).
install_gltf_validator() {
  local modules="$validator_dir/node_modules"
  if [[ -f "$modules/gltf-validator/package.json" && -f "$modules/.package-lock.json" &&
        ! "$validator_dir/package-lock.json" -nt "$modules/.package-lock.json" ]]; then
    return 0
  fi
  if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
    echo "setup: warning: no node or npm; the tests that need the glTF validator will skip" >&2
    return 0
  fi
  echo "setup: installing the glTF validator (npm ci in scripts/gltf_validator)"
  local log
  log="$(mktemp)"
  if ! npm ci --prefix "$validator_dir" --no-audit --no-fund --prefer-offline \
       --loglevel=error --fetch-retries=1 --fetch-timeout=60000 >"$log" 2>&1; then
    echo "setup: warning: could not install the glTF validator (no network?); the tests that" \
         "need it will skip. npm said:" >&2
    grep -m 4 -v '^npm error *$' "$log" | sed 's/^/setup:   /' >&2 || true
  fi
  rm -f "$log"
}

install_debian_packages
install_gltf_validator
