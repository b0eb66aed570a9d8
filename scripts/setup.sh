#!/usr/bin/env bash
# Installs the Debian 12 packages Marionette needs to build, test and run. Does nothing (not even
# apt-get update) when every one of them is already installed. Uses sudo when not run as root.
set -euo pipefail

packages=(
  build-essential cmake pkg-config                           # toolchain
  libeigen3-dev nlohmann-json3-dev libtinygltf-dev           # core
  libglfw3-dev libglm-dev libgl-dev                          # editor window
  libimgui-dev libstb-dev python3-glad                       # Dear ImGui, glad generator
  libgtest-dev libgmock-dev libbenchmark-dev                 # tests, benchmarks
  xvfb xauth libgl1-mesa-dri xdotool imagemagick             # GL and end-to-end tests (Xvfb + Mesa)
  clang-format                                               # formatting check
)

if ! command -v dpkg-query >/dev/null 2>&1; then
  echo "setup: not a Debian system; install the equivalents of: ${packages[*]}" >&2
  exit 0
fi

# One dpkg-query for all: it prints "name status" for every package it knows of.
installed="$(dpkg-query -W -f='${Package} ${Status}\n' "${packages[@]}" 2>/dev/null || true)"
missing=()
for package in "${packages[@]}"; do
  grep -qx "$package install ok installed" <<<"$installed" || missing+=("$package")
done
if ((${#missing[@]} == 0)); then exit 0; fi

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
