#!/usr/bin/env bash
# A real drag and drop on the cockpit window: starts its own Xvfb and `gyropanel`, drops a
# file with the XDND protocol (xdnd_drop.py), reads the window title, quits with SIGTERM.
#   drop_test.sh GYROPANEL FILE EXPECTED_TITLE
# Passes when the drop finishes, the title is EXPECTED_TITLE and gyropanel exits 0. Exits 77
# (ctest: skipped) when Xvfb, xdotool or python3-xlib is missing.
# GYROPANEL_LIVE_SHOTS=DIR keeps a screenshot of the window after the drop (imagemagick).
set -u
exe=$1 file=$2 expected=$3
here=$(cd "$(dirname "$0")" && pwd)
for tool in Xvfb xdotool; do
  command -v "$tool" >/dev/null || { echo "skipped: $tool is not installed"; exit 77; }
done
/usr/bin/python3 -c "import Xlib" 2>/dev/null || { echo "skipped: python3-xlib is not installed"; exit 77; }

work=$(mktemp -d /tmp/gyropanel-live-XXXXXX)
xvfb_pid="" app_pid=""
cleanup() {
  [ -n "$app_pid" ] && kill -KILL "$app_pid" 2>/dev/null
  [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null && wait "$xvfb_pid" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT

Xvfb -displayfd 3 -screen 0 1400x900x24 -nolisten tcp 3>"$work/display" >"$work/xvfb.log" 2>&1 &
xvfb_pid=$!
display=""
for _ in $(seq 100); do
  display=$(tr -dc 0-9 <"$work/display")
  [ -n "$display" ] && break
  sleep 0.1
done
[ -n "$display" ] || { echo "FAIL: Xvfb did not start"; cat "$work/xvfb.log"; exit 1; }
export DISPLAY=:$display XDG_CONFIG_HOME=$work/config XDG_STATE_HOME=$work/state
# X and Mesa libraries keep caches until exit; leaks are checked by the other tests.
export ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0

"$exe" >"$work/app.log" 2>&1 &
app_pid=$!
window=""
for _ in $(seq 100); do  # up to 10 s: a sanitizer build starts slowly
  window=$(xdotool search --name '^gyropanel - ' 2>/dev/null | head -1)
  [ -n "$window" ] && break
  sleep 0.1
done
[ -n "$window" ] || { echo "FAIL: no gyropanel window"; cat "$work/app.log"; exit 1; }
sleep 0.5  # the first frames
echo "title before: $(xdotool getwindowname "$window")"
/usr/bin/python3 "$here/xdnd_drop.py" "$window" "$file"
drop_status=$?
sleep 0.3  # SDL queues the drop; the next frame opens it
title=""
for _ in $(seq 50); do  # the new flight is simulated in the background
  title=$(xdotool getwindowname "$window")
  [ "$title" = "$expected" ] && break
  sleep 0.1
done
echo "title after:  $title"
if [ -n "${GYROPANEL_LIVE_SHOTS:-}" ] && command -v import >/dev/null; then
  mkdir -p "$GYROPANEL_LIVE_SHOTS"
  import -window root "$GYROPANEL_LIVE_SHOTS/drop-$(basename "$file").png"
fi
kill -TERM "$app_pid"
wait "$app_pid"
app_status=$?
app_pid=""
cat "$work/app.log"
status=0
[ "$drop_status" -eq 0 ] || { echo "FAIL: the drop did not finish (xdnd_drop.py exit $drop_status)"; status=1; }
[ "$title" = "$expected" ] || { echo "FAIL: the title is \"$title\", expected \"$expected\""; status=1; }
[ "$app_status" -eq 0 ] || { echo "FAIL: gyropanel exited $app_status after SIGTERM"; status=1; }
exit $status
