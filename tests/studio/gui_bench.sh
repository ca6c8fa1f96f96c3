#!/usr/bin/env bash
# Frame-time benchmark of the real window under Xvfb, per task with learning running and the same
# window paused (the baseline, measured in the same run at the same size), at three paces:
#   unpaced       --no-vsync, frames back to back: the window takes every cycle it can, the
#                 hardest case for the learner beside it (no user sees this pace);
#   interactive   the pacing as shipped while a user works: the mouse moved over the scene at
#                 60 Hz (xdotool), frames at most 60 a second;
#   idle          the pacing as shipped while nobody touches the window (10 frames a second).
# For each: the median and 95th percentile of the whole frame (event polling to buffer swap, no
# wait for the next frame; the first 30 frames are warm-up), of app.frame() alone (the panels
# and pictures) and the share of the pixels redrawn (the window redraws only what changed and
# presents nothing for a frame that changed nothing; ui/studio/retained_frame.hpp). At the
# interactive pace also the learning window drawn whole in every frame (--full-redraw), the
# reference of that change, and at the idle pace the paused window drawn whole (the paused window
# the issue's aim was set against: before this change every frame was drawn whole). Where the
# changed rectangles are copied to the screen (ui/studio/glfw_sub_buffer.hpp), at the interactive
# and idle paces also the window presented by a buffer swap (--swap-buffers: its kept frame copied
# whole into the back buffer first), learning and paused, the reference of that change. Then the
# learner's rate with the window open, idle and interactive,
# against the same learner headless (`empowered run`, as many threads, the same iterations from
# the start).
#   gui_bench.sh EMPOWERED_BINARY [FRAMES] [--json FILE]
# --json writes every figure under a stable name: gui.frame_ms.p95.<task>[_paused],
# gui.frame_ms.median.<task>[_paused], gui.app_frame_ms.p95.<task>[_paused],
# gui.app_frame_ms.median.<task>[_paused], gui.redrawn_percent.median.<task>[_paused],
# gui.p95_ratio_to_paused.<task> and gui.p95_ratio_to_paused_idle.<task> (unpaced); the same
# under gui.interactive.* (with _full_redraw figures and p95_ratio_to_full_redraw) and gui.idle.*
# (with _paused_full_redraw figures and p95_ratio_to_paused_full_redraw), both with
# _swap_buffers and _paused_swap_buffers figures and p95_ratio_to_swap_buffers;
# gui.learner_rate.<task> (idle window),
# gui.interactive.learner_rate.<task>, gui.learner_rate.<task>_headless (iterations per second)
# and gui.learner_rate_ratio.<task>, gui.interactive.learner_rate_ratio.<task>[_full_redraw].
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
# Mouse motion at 60 Hz over the scene panel for the interactive pace (one xdotool process).
mouse_chain=()
for i in $(seq 2400); do mouse_chain+=(mousemove $((500 + (i % 2) * 7)) $((200 + (i % 3) * 5)) sleep 0.0166); done
# window PACE MODE FRAMES: one run of the window; prints its report (frames, app.frame, learner).
window() {
  local pace=$1 mode=$2 n=$3 flags=() mouse=""
  [ "$mode" = paused ] && flags+=(--paused)
  [ "$mode" = full ] && flags+=(--full-redraw)
  [ "$mode" = paused_full ] && flags+=(--paused --full-redraw)
  [ "$mode" = swap ] && flags+=(--swap-buffers)
  [ "$mode" = paused_swap ] && flags+=(--paused --swap-buffers)
  [ "$pace" = unpaced ] && flags+=(--no-vsync)
  if [ "$pace" = interactive ]; then
    (sleep 0.3; exec xdotool "${mouse_chain[@]}") >/dev/null 2>&1 &
    mouse=$!
  fi
  XDG_CONFIG_HOME="$out" "$bin" gui --task "$task" --frame-times --quit-after-frames "$n" --output-dir "$out" \
    "${flags[@]}" 2>/dev/null | grep -A2 '^frames' | tr '\n' ' '
  if [ -n "$mouse" ]; then kill "$mouse" 2>/dev/null || true; wait "$mouse" 2>/dev/null || true; fi
}
# The learner's iterations per second and its last iteration and threads, from a report.
learner_of() { sed -E 's/.*learner: [0-9]+ iterations \(([0-9]+) to ([0-9]+)\) in .* = ([0-9.]+) per second, ([0-9]+) threads.*/\3 \2 \4/'; }
for task in reacher table-tennis puck; do
  # (130 idle frames: 13 s at the idle rate.)
  for pace in unpaced interactive idle; do
    n=$frames
    [ "$pace" = idle ] && n=130
    modes="learning paused"
    [ "$pace" = interactive ] && modes="learning paused full swap paused_swap"
    [ "$pace" = idle ] && modes="learning paused paused_full swap paused_swap"
    for mode in $modes; do
      report=$(window "$pace" "$mode" "$n")
      printf '%-13s %-11s %-8s %s\n' "$task" "$pace" "$mode" "$(echo "$report" | sed -E 's/ learner:.*//')"
      echo "$task $pace $mode $report" >> "$out/figures.txt"
      if [ "$mode" = full ]; then
        read -r rate last threads < <(echo "$report" | learner_of)
        echo "$task interactive_full rate $rate $last $threads" >> "$out/figures.txt"
        full_rate=$rate
      fi
      if [ "$mode" = learning ] && [ "$pace" != unpaced ]; then
        read -r rate last threads < <(echo "$report" | learner_of)
        echo "$task $pace rate $rate $last $threads" >> "$out/figures.txt"
        [ "$pace" = idle ] && { idle_last=$last; idle_threads=$threads; idle_rate=$rate; }
        [ "$pace" = interactive ] && interactive_rate=$rate
      fi
    done
  done
  # The learner headless on as many threads, as many iterations as the idle window's ran: the
  # reference of both rates (the interactive window runs fewer of the same iterations).
  rm -rf "$out/headless"
  "$bin" run --task "$task" --trials 1 --iterations "$idle_last" --threads "$idle_threads" --out "$out/headless" >/dev/null
  headless_rate=$(python3 -c "import json,sys; print($idle_last / json.load(open(sys.argv[1]))['wall_seconds'])" \
                    "$out/headless/summary.json")
  printf '%-13s learner  window idle %.2f, interactive %.2f (drawn whole %.2f) / headless %.2f iterations per second (%s threads)\n' \
    "$task" "$idle_rate" "$interactive_rate" "$full_rate" "$headless_rate" "$idle_threads"
  echo "$task headless rate $headless_rate" >> "$out/figures.txt"
done
if [ -n "$json" ]; then
  python3 - "$out/figures.txt" "$json" <<'PY'
import json, os, re, sys, tempfile
figures = {}
headless = {}
rates = []
prefix = {"unpaced": "gui.", "interactive": "gui.interactive.", "idle": "gui.idle."}
for line in open(sys.argv[1]):
    task, pace, mode, report = (line.rstrip("\n").split(" ", 3) + [""])[:4]
    if pace == "headless":
        headless[task] = float(report.split()[0])
        continue
    if mode == "rate":
        rates.append((task, pace, float(report.split()[0])))
        continue
    suffix = {"learning": "", "paused": "_paused", "full": "_full_redraw", "paused_full": "_paused_full_redraw",
              "swap": "_swap_buffers", "paused_swap": "_paused_swap_buffers"}[mode]
    whole = re.search(r"median ([\d.]+) ms\s+p95 ([\d.]+) ms", report)
    frame = re.search(r"app\.frame\(\) \(panels, pictures\): median ([\d.]+) ms, p95 ([\d.]+) ms", report)
    redrawn = re.search(r"pixels redrawn: median ([\d.e+-]+) %, p95 ([\d.e+-]+) %", report)
    if not whole or not frame or not redrawn:
        sys.exit("gui_bench: no frame times for %s (%s, %s): %r" % (task, pace, mode, report))
    p = prefix[pace]
    figures[p + "frame_ms.median." + task + suffix] = float(whole.group(1))
    figures[p + "frame_ms.p95." + task + suffix] = float(whole.group(2))
    figures[p + "app_frame_ms.median." + task + suffix] = float(frame.group(1))
    figures[p + "app_frame_ms.p95." + task + suffix] = float(frame.group(2))
    figures[p + "redrawn_percent.median." + task + suffix] = float(redrawn.group(1))
    if mode == "paused":
        figures[p + "p95_ratio_to_paused." + task] = (figures[p + "frame_ms.p95." + task] /
                                                     figures[p + "frame_ms.p95." + task + "_paused"])
    if mode == "paused_full":
        figures[p + "p95_ratio_to_paused_full_redraw." + task] = (
            figures[p + "frame_ms.p95." + task] / figures[p + "frame_ms.p95." + task + "_paused_full_redraw"])
    if mode == "swap":
        figures[p + "p95_ratio_to_swap_buffers." + task] = (figures[p + "frame_ms.p95." + task] /
                                                           figures[p + "frame_ms.p95." + task + "_swap_buffers"])
    if mode == "full":
        figures[p + "p95_ratio_to_full_redraw." + task] = (figures[p + "frame_ms.p95." + task] /
                                                          figures[p + "frame_ms.p95." + task + "_full_redraw"])
# The aim as the issue words it: every pace's learning window against the paused idle window.
for key in list(figures):
    m = re.match(r"(gui\.(?:interactive\.|idle\.)?)frame_ms\.p95\.([\w-]+)$", key)
    if m and "gui.idle.frame_ms.p95." + m.group(2) + "_paused" in figures:
        figures[m.group(1) + "p95_ratio_to_paused_idle." + m.group(2)] = (
            figures[key] / figures["gui.idle.frame_ms.p95." + m.group(2) + "_paused"])
for task, pace, rate in rates:
    p = "gui." if pace == "idle" else "gui.interactive."
    suffix = "_full_redraw" if pace == "interactive_full" else ""
    figures[p + "learner_rate." + task + suffix] = rate
    figures[p + "learner_rate_ratio." + task + suffix] = rate / headless[task]
for task, rate in headless.items():
    figures["gui.learner_rate." + task + "_headless"] = rate
path = sys.argv[2]
fd, tmp = tempfile.mkstemp(dir=os.path.dirname(os.path.abspath(path)) or ".")
with os.fdopen(fd, "w") as f:
    json.dump({"size": "1280x720", "figures": figures}, f, indent=2, sort_keys=True)
    f.write("\n")
os.replace(tmp, path)  # atomically: a killed run leaves the old file
print("wrote", path)
PY
fi
