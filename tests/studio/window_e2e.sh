#!/usr/bin/env bash
# End-to-end test of the real window under Xvfb: the app starts, draws, answers xdotool input
# (a mouse drag moves the Outcomes window, which imgui.ini then records; F12 writes a window
# screenshot of the window's size with the app drawn in it; Ctrl+Q quits) and exits 0.
#   window_e2e.sh EMPOWERED_BINARY OUT_DIR
set -euo pipefail
bin="$1"
out="$2"
rm -rf "$out"
mkdir -p "$out/config" "$out/shots"

app=""
xvfb=""
cleanup() {
  [ -n "$app" ] && kill "$app" 2>/dev/null || true
  # Wait for the server to go: a run straight after this one must not find it still listening.
  [ -n "$xvfb" ] && { kill "$xvfb" 2>/dev/null; wait "$xvfb" 2>/dev/null; } || true
}
trap cleanup EXIT
# Xvfb on the first display number without a lock file, ready when a client can connect: the
# socket file appears before the server listens on it (a window opened in between fails with
# "Failed to open display"); x11-utils is in the set-up. A server that exits at once (its
# display still held by an earlier server shutting down) is tried again on the next free
# number, its log shown.
display=""
tries=0
for n in $(seq 90 140); do
  if [ -e "/tmp/.X${n}-lock" ] || [ -e "/tmp/.X11-unix/X${n}" ]; then continue; fi
  [ "$tries" -lt 3 ] || break
  tries=$((tries + 1))
  Xvfb ":$n" -screen 0 1280x720x24 -nolisten tcp >"$out/xvfb.log" 2>&1 &
  xvfb=$!
  for _ in $(seq 200); do
    kill -0 "$xvfb" 2>/dev/null || break
    # Answered by our server, not by one of an earlier run still shutting down (ours then exits).
    if xdpyinfo -display ":$n" >/dev/null 2>&1; then
      sleep 0.2
      kill -0 "$xvfb" 2>/dev/null && display=":$n"
      break
    fi
    sleep 0.1
  done
  [ -n "$display" ] && break
  echo "Xvfb :$n did not start (trying the next display):"
  cat "$out/xvfb.log"
  kill "$xvfb" 2>/dev/null || true
  wait "$xvfb" 2>/dev/null || true
  xvfb=""
done
[ -n "$display" ] || { echo "no X display could be started ($tries tried)"; exit 1; }
export DISPLAY="$display"

# wait_for_window LOG: sets wid to the app's window (up to 20 s); fails if the app ($app) exits
# first, with its log.
wait_for_window() {
  wid=""
  for _ in $(seq 100); do
    wid=$(xdotool search --name "Empowered Skills Studio" 2>/dev/null | head -n1 || true)
    [ -n "$wid" ] && return 0
    kill -0 "$app" 2>/dev/null || { echo "app exited early:"; cat "$1"; exit 1; }
    sleep 0.2
  done
  echo "no window appeared"; cat "$1"; exit 1
}

XDG_CONFIG_HOME="$out/config" "$bin" gui --samples 20 --output-dir "$out/shots" --quit-after-frames 100000 --frame-times \
  >"$out/app.log" 2>&1 &
app=$!

# Wait for the window, then send input.
wait_for_window "$out/app.log"
sleep 2  # a few frames with learning running
# Without a window manager focus is not given to new windows: focus it, then send real (XTEST)
# key presses; retried because the first events can arrive before GLFW maps the window.
send_key() {
  xdotool windowfocus --sync "$wid" 2>/dev/null || xdotool windowfocus "$wid" 2>/dev/null || true
  xdotool key "$1" 2>/dev/null || xdotool key --window "$wid" "$1" 2>/dev/null || true
}
# A real drag on the Outcomes window's title bar (top right, at x = 1000, y = 9 in the default
# layout) moves the window 200 px down; ImGui keeps window positions in imgui.ini.
drag_outcomes() {
  xdotool mousemove --window "$wid" 1000 9 && sleep 0.3 && xdotool mousedown 1 && sleep 0.3 &&
    xdotool mousemove --window "$wid" 980 100 && sleep 0.3 && xdotool mousemove --window "$wid" 960 209 &&
    sleep 0.3 && xdotool mouseup 1 && sleep 0.3
}
drag_outcomes || { echo "xdotool could not drag"; exit 1; }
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
ini="$out/config/empowered-skills/imgui.ini"
pos=$(awk '/^\[Window\]\[Outcomes\]/{f=1; next} /^\[/{f=0} f && /^Pos=/{print; exit}' "$ini")
y=${pos##*,}
[[ "$y" =~ ^-?[0-9]+$ ]] || { echo "no position of the Outcomes window in imgui.ini:"; cat "$ini"; exit 1; }
[ "$y" -ge 150 ] || { echo "the drag did not move the Outcomes window ($pos)"; cat "$ini"; exit 1; }
shot=$(ls "$out/shots"/window-*.png | head -n1)
size=$(identify -format "%wx%h" "$shot")
[ "$size" = "1280x720" ] || { echo "screenshot $shot is $size, not the window's 1280x720"; exit 1; }
# Drawn, not blank: the panels, plots and text give thousands of colours (a blank or one-colour
# window a handful).
colours=$(identify -format "%k" "$shot")
[ "$colours" -ge 500 ] || { echo "screenshot $shot has only $colours colours"; exit 1; }
# The pictures are drawn in an EGL surfaceless context on rasteriser threads of their own: the
# fallback (a hidden window sharing the window's rasteriser) says so, and Debian 12 has EGL.
if grep -q "pictures share the window's rasteriser\|pictures are drawn on the UI thread" "$out/app.log"; then
  echo "the picture thread has no context of its own:"; cat "$out/app.log"; exit 1
fi
# ... and it drew. (How many depends on the load: at nice 15 beside a full test run it drew 7 in
# 3.5 s, idle 130; PictureThread.ASubmitAloneDoesNotWakeItAWakeDoes tests when it is woken.)
drawn=$(sed -nE 's/^pictures: ([0-9]+) drawn on the picture thread/\1/p' "$out/app.log")
[ "${drawn:-0}" -ge 1 ] || { echo "the picture thread drew no picture:"; cat "$out/app.log"; exit 1; }
# A paused window nobody touches redraws nothing and presents nothing (retained_frame.hpp); what
# the X server shows is still the window's frame, though only the rectangles that changed reach
# the screen (glfw_sub_buffer.hpp): the window captured from the server mid-run against the
# app's own screenshot of its last frame (the same picture but for the status line's frame time,
# redrawn twice a second). In between, the window is resized (the back buffer is the kept frame:
# Mesa must learn its new size) and Step is clicked once: one iteration, so the pictures, curves
# and numbers change where the rest of the window does not.
# (300 frames: 60 a second until a second after the click, then 10: the app is still running when
# the screen is captured.)
XDG_CONFIG_HOME="$out/config" "$bin" gui --paused --samples 20 --output-dir "$out/shots" --quit-after-frames 300 \
  --frame-times --screenshot "$out/paused.png" >"$out/paused.log" 2>&1 &
app=$!
wait_for_window "$out/paused.log"
sleep 1
xdotool windowsize "$wid" 1200 700 || { echo "xdotool could not resize the window"; exit 1; }
sleep 0.5
# Step, in the Controls panel of the default layout (at 123, 293), then the mouse off the panels.
xdotool mousemove --window "$wid" 123 293 && sleep 0.3 && xdotool click 1 && sleep 0.3 &&
  xdotool mousemove --window "$wid" 640 715 || { echo "xdotool could not click Step"; exit 1; }
sleep 3  # (the first second at 60 frames a second: the window's own events wake it; then 10)
# (There is no window manager: the window is at the screen's top left corner, cropped out of it
# below. -screen: read the screen's pixels, the windows' contents with them.)
timeout 20 import -screen -window root "$out/server.png" 2>/dev/null || { echo "could not capture the screen"; exit 1; }
wait "$app" || { echo "the paused app failed"; cat "$out/paused.log"; exit 1; }
app=""
stepped=$(sed -nE 's/^learner: .* to ([0-9]+)\) in .*/\1/p' "$out/paused.log")
[ "${stepped:-0}" -ge 1 ] || { echo "the click on Step ran no iteration:"; cat "$out/paused.log"; exit 1; }
redrawn=$(sed -nE 's/.*pixels redrawn: median ([0-9.e+-]+) %.*/\1/p' "$out/paused.log")
[ "$redrawn" = "0" ] || { echo "the paused window redrew ${redrawn:-?} % of its pixels (median), not 0:"; cat "$out/paused.log"; exit 1; }
paused_size=$(identify -format "%wx%h" "$out/paused.png")
[ "$paused_size" = "1200x700" ] || { echo "the resized window's screenshot is $paused_size, not 1200x700"; exit 1; }
convert "$out/server.png" -crop 1200x700+0+0 +repage "$out/server_window.png"
differ=$(compare -metric AE -fuzz 2% "$out/server_window.png" "$out/paused.png" null: 2>&1 || true)
[[ "$differ" =~ ^[0-9]+$ ]] || { echo "could not compare the window with the screenshot: $differ"; exit 1; }
[ "$differ" -le 8400 ] || { echo "the X server shows another picture than the app drew: $differ pixels differ (1 % is 8400)"; exit 1; }
echo "window e2e ok: drag moved Outcomes to $pos, screenshot $shot ($size, $colours colours), $drawn pictures, exit 0;" \
  "paused: nothing redrawn (median), resized, $stepped step, the server's window within $differ pixels of the app's frame"
