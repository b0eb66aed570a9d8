#!/usr/bin/env bash
# Installs what is missing, builds into ./build (or $BUILD_DIR), then runs marionette with the
# given arguments: none opens the editor on the default character; `eval ...`, `info ...` run a
# command line verb. Build output goes to stderr, so `-o -` output on stdout stays clean.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export BUILD_DIR="${BUILD_DIR:-$root/build}"

bash "$root/scripts/setup.sh" >&2
bash "$root/scripts/build.sh" >&2
exec "$BUILD_DIR/app/marionette" "$@"
