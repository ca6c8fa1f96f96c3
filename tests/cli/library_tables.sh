#!/usr/bin/env bash
# The measurements of issue 14 behind the README's "Skill libraries" tables (label bench, not in
# the test command): libraries learned by REPS and by Empowered Skills at the paper's three betas
# on each task (one trial of the Table I / Table II setting, the last 10 iterations' samples);
# for each, `select` over 100 targets inside the library's reach and 100 over the task's region of
# interest, without refinement and with --refine 50; then, on table tennis, 1,000 rallies per
# chooser and opponent. Prints the tables as Markdown.
#
#   tests/cli/library_tables.sh path/to/empowered [work dir]
set -euo pipefail
bin="$(realpath "$1")"
root="$(cd "$(dirname "$0")/../.." && pwd)"
work="${2:-$(mktemp -d)}"
mkdir -p "$work" && cd "$work"
threads=$(nproc)

declare -A rows=(
  [reacher]="REPS|Empowered beta=100|Empowered beta=1000|Empowered beta=10000"
  [table-tennis]="REPS|Empowered beta=10|Empowered beta=100|Empowered beta=1000"
)
declare -A presets=([reacher]=reacher_table1.json [table-tennis]=table_tennis_table2.json)

name_of() { echo "$1" | tr -c 'A-Za-z0-9\n' '_'; }

for task in reacher table-tennis; do
  IFS='|' read -ra labels <<<"${rows[$task]}"
  for row in "${labels[@]}"; do
    n="${task}_$(name_of "$row")"
    if [[ ! -f "$n.lib.json" ]]; then
      "$bin" run --preset "$root/assets/presets/${presets[$task]}" --row "$row" --trials 1 --threads "$threads" \
        --keep-last 10 --out "$n.run" >/dev/null
      "$bin" library build --run "$n.run" --out "$n.lib.json" >/dev/null
    fi
    for targets in hull region; do
      for refine in 0 50; do
        out="$n.select_${targets}_${refine}.json"
        [[ -f "$out" ]] || "$bin" select --library "$n.lib.json" --targets "$targets" --count 100 --refine "$refine" \
          --threads "$threads" --seed 1 --out "$out" >/dev/null
      done
    done
  done
done

python3 - "$work" <<'PY'
import json, sys, glob, os
work = sys.argv[1]
print("| task | library | hull: median / p90 | hull, refine 50 | region: median / p90 | region, refine 50 | region targets outside the reach |")
print("|---|---|---|---|---|---|---|")
for task, labels in (("reacher", ["REPS", "Empowered beta=100", "Empowered beta=1000", "Empowered beta=10000"]),
                     ("table-tennis", ["REPS", "Empowered beta=10", "Empowered beta=100", "Empowered beta=1000"])):
    for row in labels:
        n = task + "_" + "".join(c if c.isalnum() else "_" for c in row)
        cells = []
        for targets in ("hull", "region"):
            for refine in (0, 50):
                s = json.load(open(os.path.join(work, f"{n}.select_{targets}_{refine}.json")))
                cells.append("%.3f / %.3f %s" % (s["distance"]["median"], s["distance"]["p90"], s["unit"]))
        outside = json.load(open(os.path.join(work, f"{n}.select_region_0.json")))["outside_reach"]
        print(f"| {task} | {row} | " + " | ".join(cells) + f" | {outside} of 100 |")
PY

echo
for row in "REPS" "Empowered beta=10" "Empowered beta=100" "Empowered beta=1000"; do
  n="table-tennis_$(name_of "$row")"
  for opponent in gaussian nn; do
    for chooser in fixed random adaptive; do
      out="$n.rally_${opponent}_${chooser}"
      [[ -f "$out/summary.json" ]] || "$bin" rally --library "$n.lib.json" --opponent "$opponent" --chooser "$chooser" \
        --rallies 1000 --seed 1 --threads "$threads" --opponent-preset "$root/assets/presets/opponent.json" \
        --out "$out" >/dev/null
    done
  done
done
python3 - "$work" <<'PY'
import json, sys, os
work = sys.argv[1]
print("| library | opponent | fixed: on table / won | random: on table / won | adaptive: on table / won |")
print("|---|---|---|---|---|")
for row in ["REPS", "Empowered beta=10", "Empowered beta=100", "Empowered beta=1000"]:
    n = "table-tennis_" + "".join(c if c.isalnum() else "_" for c in row)
    for opponent in ("gaussian", "nn"):
        cells = []
        for chooser in ("fixed", "random", "adaptive"):
            s = json.load(open(os.path.join(work, f"{n}.rally_{opponent}_{chooser}", "summary.json")))
            cells.append("%.3f / %.3f" % (s["on_table"], s["won"]))
        print(f"| {row} | {opponent} | " + " | ".join(cells) + " |")
PY
