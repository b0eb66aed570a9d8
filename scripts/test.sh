#!/usr/bin/env bash
# Installs what is missing, builds into ./build (or $BUILD_DIR) and runs every test with ctest:
# the end-to-end tests one at a time, the others on every core. Arguments go to ctest instead
# (e.g. -R GlContext). With no DISPLAY set, the GL and end-to-end tests run
# on a private Xvfb server started here and stopped on exit.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export BUILD_DIR="${BUILD_DIR:-$root/build}"

xvfb_pid=""
xvfb_dir=""

stop_xvfb() {
  if [[ -n "$xvfb_pid" ]]; then
    kill "$xvfb_pid" 2>/dev/null || true
    wait "$xvfb_pid" 2>/dev/null || true
  fi
  if [[ -n "$xvfb_dir" ]]; then rm -rf "$xvfb_dir"; fi
}

# Starts Xvfb on the first free display number (Xvfb picks it and writes it to fd 3 once it
# accepts connections), waits for it, and exports DISPLAY.
start_xvfb() {
  xvfb_dir="$(mktemp -d)"
  trap stop_xvfb EXIT
  trap 'exit 130' INT TERM
  Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp \
    3>"$xvfb_dir/display" 2>"$xvfb_dir/log" &
  xvfb_pid=$!
  for _ in $(seq 200); do
    [[ -s "$xvfb_dir/display" ]] && break
    if ! kill -0 "$xvfb_pid" 2>/dev/null; then
      echo "test: Xvfb failed to start:" >&2
      cat "$xvfb_dir/log" >&2
      exit 1
    fi
    sleep 0.05
  done
  if [[ ! -s "$xvfb_dir/display" ]]; then
    echo "test: Xvfb did not come up within 10 seconds" >&2
    exit 1
  fi
  export DISPLAY=":$(head -n 1 "$xvfb_dir/display")"
  echo "test: no DISPLAY set; running on Xvfb $DISPLAY"
}

bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh"
if [[ -z "${DISPLAY:-}" ]]; then start_xvfb; fi
cd "$BUILD_DIR"
if (($# > 0)); then
  ctest --output-on-failure "$@"
else
  # The end-to-end tests drive the one X display with real input, so they run one at a time;
  # everything else runs on every core.
  ctest --output-on-failure -E EndToEnd -j"$(nproc)"
  ctest --output-on-failure -R EndToEnd
fi
