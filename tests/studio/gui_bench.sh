#!/usr/bin/env bash
# Frame-time benchmark of the real window under Xvfb with learning running, one run per task:
# prints the median and 95th percentile frame time (work from event polling to buffer swap,
# no vsync wait; the first 30 frames are warm-up).
#   gui_bench.sh EMPOWERED_BINARY [FRAMES]
set -euo pipefail
bin="$1"
frames="${2:-600}"
out="$(mktemp -d)"
display=""
for n in $(seq 141 190); do
  if [ ! -e "/tmp/.X${n}-lock" ] && [ ! -e "/tmp/.X11-unix/X${n}" ]; then display=":$n"; break; fi
done
[ -n "$display" ] || { echo "no free X display"; exit 1; }
Xvfb "$display" -screen 0 1280x720x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null || true; rm -rf "$out"' EXIT
for _ in $(seq 50); do xdpyinfo -display "$display" >/dev/null 2>&1 && break; sleep 0.1; done
export DISPLAY="$display"
for task in reacher table-tennis; do
  line=$(XDG_CONFIG_HOME="$out" "$bin" gui --task "$task" --no-vsync --frame-times --quit-after-frames "$frames" \
           --output-dir "$out" 2>/dev/null | grep -A1 '^frames')
  printf '%-13s %s\n' "$task" "$line"
done
