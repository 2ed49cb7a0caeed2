#!/usr/bin/env bash
# Remakes docs/images/editor-flight1.png: the cockpit window with its table editor open on
# flight 1, screenshot under its own Xvfb (the editor is part of the window only, so
# `gyropanel render` cannot draw it). Needs xvfb, xdotool and imagemagick
# (scripts/install-deps.sh --extras).
# Usage: scripts/make-editor-screenshot.sh [path/to/gyropanel]   (default: build/gyropanel)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exe="${1:-$root/build/gyropanel}"
[[ -x "$exe" ]] || { echo "make-editor-screenshot: build first (cmake --build build) or pass the path" >&2; exit 2; }
for tool in Xvfb xdotool import; do
  command -v "$tool" >/dev/null || { echo "make-editor-screenshot: $tool is missing (scripts/install-deps.sh --extras)" >&2; exit 2; }
done
work=$(mktemp -d /tmp/gyropanel-shot-XXXXXX)
xvfb_pid="" app_pid=""
cleanup() {
  [[ -n "$app_pid" ]] && kill "$app_pid" 2>/dev/null && wait "$app_pid" 2>/dev/null
  [[ -n "$xvfb_pid" ]] && kill "$xvfb_pid" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT

Xvfb -displayfd 3 -screen 0 1600x900x24 -nolisten tcp 3>"$work/display" 2>/dev/null &
xvfb_pid=$!
for _ in $(seq 100); do [[ -s "$work/display" ]] && break; sleep 0.1; done
export DISPLAY=:$(tr -dc 0-9 <"$work/display") XDG_CONFIG_HOME=$work/config XDG_STATE_HOME=$work/state
mkdir -p "$XDG_CONFIG_HOME/gyropanel"
# The window's size and the pane with its Table tab, as a returning user would have them.
printf '%s\n' window_width=1560 window_height=860 side_pane=1 side_pane_width=640 side_pane_tab=Table \
  >"$XDG_CONFIG_HOME/gyropanel/settings.ini"
"$exe" --units aviation >/dev/null 2>&1 &
app_pid=$!
window=""
for _ in $(seq 100); do
  window=$(xdotool search --name '^gyropanel - ' 2>/dev/null | head -1) && [[ -n "$window" ]] && break
  sleep 0.1
done
[[ -n "$window" ]] || { echo "make-editor-screenshot: no window" >&2; exit 1; }
sleep 1.5  # flight 1 replays from 0:00; the picture is of its first second
import -window "$window" "$root/docs/images/editor-flight1.png"
echo "make-editor-screenshot: wrote docs/images/editor-flight1.png"
