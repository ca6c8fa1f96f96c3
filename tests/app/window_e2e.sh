#!/usr/bin/env bash
# End-to-end test of the real window under Xvfb: the app starts, draws, answers xdotool input
# (F12 writes a window screenshot, Ctrl+Q quits) and exits 0; a --screenshot at the last frame
# is the fallback proof that it drew if the window manager-less Xvfb drops focus.
#   window_e2e.sh EMPOWERED_BINARY OUT_DIR
set -euo pipefail
bin="$1"
out="$2"
rm -rf "$out"
mkdir -p "$out/config" "$out/shots"

# A free display number: the first without a lock file.
display=""
for n in $(seq 90 140); do
  if [ ! -e "/tmp/.X${n}-lock" ] && [ ! -e "/tmp/.X11-unix/X${n}" ]; then display=":$n"; break; fi
done
[ -n "$display" ] || { echo "no free X display"; exit 1; }

Xvfb "$display" -screen 0 1280x720x24 -nolisten tcp >"$out/xvfb.log" 2>&1 &
xvfb=$!
app=""
cleanup() {
  [ -n "$app" ] && kill "$app" 2>/dev/null || true
  kill "$xvfb" 2>/dev/null || true
}
trap cleanup EXIT
for _ in $(seq 50); do
  xdpyinfo -display "$display" >/dev/null 2>&1 && break
  [ -e "/tmp/.X11-unix/X${display#:}" ] && break
  sleep 0.1
done
export DISPLAY="$display"

XDG_CONFIG_HOME="$out/config" "$bin" gui --samples 20 --output-dir "$out/shots" --quit-after-frames 100000 \
  >"$out/app.log" 2>&1 &
app=$!

# Wait for the window, then send input.
wid=""
for _ in $(seq 100); do
  wid=$(xdotool search --name "Empowered Skills Studio" 2>/dev/null | head -n1 || true)
  [ -n "$wid" ] && break
  kill -0 "$app" 2>/dev/null || { echo "app exited early:"; cat "$out/app.log"; exit 1; }
  sleep 0.2
done
[ -n "$wid" ] || { echo "no window appeared"; cat "$out/app.log"; exit 1; }
sleep 2  # a few frames with learning running
# Without a window manager focus is not given to new windows: focus it, then send real (XTEST)
# key presses; retried because the first events can arrive before GLFW maps the window.
send_key() {
  xdotool windowfocus --sync "$wid" 2>/dev/null || xdotool windowfocus "$wid" 2>/dev/null || true
  xdotool key "$1" 2>/dev/null || xdotool key --window "$wid" "$1" 2>/dev/null || true
}
xdotool mousemove --window "$wid" 640 360 click 1 2>/dev/null || true
for attempt in 1 2 3 4 5; do
  send_key F12
  for _ in $(seq 20); do
    ls "$out/shots"/window-*.png >/dev/null 2>&1 && break 2
    sleep 0.1
  done
done
ls "$out/shots"/window-*.png >/dev/null 2>&1 || { echo "F12 wrote no screenshot"; cat "$out/app.log"; exit 1; }
for attempt in 1 2 3 4 5; do
  send_key ctrl+q
  for _ in $(seq 20); do
    kill -0 "$app" 2>/dev/null || break 2
    sleep 0.1
  done
done
status=0
if kill -0 "$app" 2>/dev/null; then echo "Ctrl+Q did not close the app"; exit 1; fi
wait "$app" || status=$?
app=""
[ "$status" -eq 0 ] || { echo "app exited with $status"; cat "$out/app.log"; exit 1; }
[ -s "$out/config/empowered-skills/imgui.ini" ] || { echo "layout (imgui.ini) was not saved"; exit 1; }
shot=$(ls "$out/shots"/window-*.png | head -n1)
size=$(identify -format "%wx%h" "$shot" 2>/dev/null || echo unknown)
echo "window e2e ok: screenshot $shot ($size), layout saved, exit 0"
