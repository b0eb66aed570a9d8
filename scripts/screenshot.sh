#!/usr/bin/env bash
# Makes the README's editor screenshot (docs/images/editor.png): builds, opens the editor on the
# default character on a private Xvfb server, selects the right upper arm, shows its weight heat
# map and onion skin, scrubs to frame 24 and captures the screen (ImageMagick's import).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export BUILD_DIR="${BUILD_DIR:-$root/build}"
out="${1:-$root/docs/images/editor.png}"
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh"

work="$(mktemp -d)"
cleanup() {
  [[ -n "${app:-}" ]] && kill "$app" 2>/dev/null || true
  [[ -n "${xvfb:-}" ]] && kill "$xvfb" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp 3>"$work/display" 2>"$work/xvfb.log" &
xvfb=$!
for _ in $(seq 200); do [[ -s "$work/display" ]] && break; sleep 0.05; done
export DISPLAY=":$(head -n 1 "$work/display")"

MARIONETTE_REPORT_FILE="$work/report.json" XDG_CONFIG_HOME="$work" \
  "$BUILD_DIR/app/marionette" >"$work/app.log" 2>&1 &
app=$!
for _ in $(seq 200); do [[ -s "$work/report.json" ]] && break; sleep 0.05; done
window="$(xdotool search --sync --onlyvisible --name '^Marionette' | head -1)"
xdotool windowmove "$window" 0 0
xdotool windowfocus --sync "$window"
sleep 0.5
# Scrub to frame 24 on the ruler, then click the right forearm and turn on the views.
read -r ruler_y frame_x < <(python3 -c "
import json; r = json.load(open('$work/report.json'))['ruler']
print(int(r['y']), int(r['frame0_x'] + 24 * r['pixels_per_frame']))")
xdotool mousemove "$frame_x" "$ruler_y"; sleep 0.2; xdotool click 1; sleep 0.5
read -r bx by < <(python3 -c "
import json; r = json.load(open('$work/report.json'))
b = [b for b in r['bones'] if b['bone'] == 'upper_arm.R'][0]; print(int(b['x']), int(b['y']))")
xdotool mousemove "$bx" "$by"; sleep 0.2; xdotool click 1; sleep 0.3
xdotool key alt+o; sleep 0.2; xdotool key alt+w
xdotool mousemove 640 780; sleep 4  # the status bar's frame time settles after start-up
mkdir -p "$(dirname "$out")"
import -window root "$out"
echo "screenshot: $out"
