#!/usr/bin/env bash
# Frame-time benchmark of the real window under Xvfb, per task with learning running and the same
# window paused (the idle baseline, measured in the same run at the same size): the median and
# 95th percentile of the whole frame (event polling to buffer swap, no vsync wait; the first 30
# frames are warm-up) and of app.frame() alone (the panels and pictures). Then the learner's
# rate with the window open as a user gets it (frames paced, no input) against the same learner
# headless (`empowered run`, as many threads, the same iterations from the start).
#   gui_bench.sh EMPOWERED_BINARY [FRAMES] [--json FILE]
# --json writes every figure under a stable name: gui.frame_ms.p95.<task>[_paused],
# gui.frame_ms.median.<task>[_paused], gui.app_frame_ms.p95.<task>[_paused],
# gui.app_frame_ms.median.<task>[_paused], gui.p95_ratio_to_paused.<task>,
# gui.learner_rate.<task> and gui.learner_rate.<task>_headless (iterations per second) and
# gui.learner_rate_ratio.<task>.
set -euo pipefail
bin="$1"
frames="${2:-600}"
json=""
if [ "${3:-}" = "--json" ]; then json="${4:?--json needs a file}"; fi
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
: > "$out/figures.txt"
for task in reacher table-tennis puck; do
  for mode in learning paused; do
    flags=()
    [ "$mode" = paused ] && flags=(--paused)
    report=$(XDG_CONFIG_HOME="$out" "$bin" gui --task "$task" --no-vsync --frame-times --quit-after-frames "$frames" \
               --output-dir "$out" "${flags[@]}" 2>/dev/null | grep -A1 '^frames')
    printf '%-13s %-8s %s\n' "$task" "$mode" "$(echo "$report" | tr '\n' ' ')"
    echo "$task $mode $(echo "$report" | tr '\n' ' ')" >> "$out/figures.txt"
  done
  # The learner with the window paced as a user gets it (130 frames: 13 s at the idle rate).
  rate=$(XDG_CONFIG_HOME="$out" "$bin" gui --task "$task" --frame-times --quit-after-frames 130 --output-dir "$out" \
           2>/dev/null | grep '^learner:')
  read -r window_rate last threads < <(echo "$rate" | sed -E 's/.* to ([0-9]+)\) in .* = ([0-9.]+) per second, ([0-9]+) threads/\2 \1 \3/')
  rm -rf "$out/headless"
  "$bin" run --task "$task" --trials 1 --iterations "$last" --threads "$threads" --out "$out/headless" >/dev/null
  headless_rate=$(python3 -c "import json,sys; print($last / json.load(open(sys.argv[1]))['wall_seconds'])" \
                    "$out/headless/summary.json")
  printf '%-13s learner  window %.2f / headless %.2f iterations per second (%s threads)\n' "$task" "$window_rate" \
    "$headless_rate" "$threads"
  echo "$task rate $window_rate $headless_rate" >> "$out/figures.txt"
done
if [ -n "$json" ]; then
  python3 - "$out/figures.txt" "$json" <<'PY'
import json, os, re, sys, tempfile
figures = {}
for line in open(sys.argv[1]):
    task, mode, report = line.split(" ", 2)
    if mode == "rate":
        window, headless = (float(x) for x in report.split())
        figures["gui.learner_rate." + task] = window
        figures["gui.learner_rate." + task + "_headless"] = headless
        figures["gui.learner_rate_ratio." + task] = window / headless
        continue
    suffix = "" if mode == "learning" else "_paused"
    whole = re.search(r"median ([\d.]+) ms\s+p95 ([\d.]+) ms", report)
    frame = re.search(r"app\.frame\(\) \(panels, pictures\): median ([\d.]+) ms, p95 ([\d.]+) ms", report)
    if not whole or not frame:
        sys.exit("gui_bench: no frame times for %s (%s): %r" % (task, mode, report))
    figures["gui.frame_ms.median." + task + suffix] = float(whole.group(1))
    figures["gui.frame_ms.p95." + task + suffix] = float(whole.group(2))
    figures["gui.app_frame_ms.median." + task + suffix] = float(frame.group(1))
    figures["gui.app_frame_ms.p95." + task + suffix] = float(frame.group(2))
for task in sorted({k.split(".")[-1] for k in figures if k.startswith("gui.frame_ms.") and not k.endswith("_paused")}):
    figures["gui.p95_ratio_to_paused." + task] = figures["gui.frame_ms.p95." + task] / figures["gui.frame_ms.p95." + task + "_paused"]
path = sys.argv[2]
fd, tmp = tempfile.mkstemp(dir=os.path.dirname(os.path.abspath(path)) or ".")
with os.fdopen(fd, "w") as f:
    json.dump({"size": "1280x720", "figures": figures}, f, indent=2, sort_keys=True)
    f.write("\n")
os.replace(tmp, path)  # atomically: a killed run leaves the old file
print("wrote", path)
PY
fi
