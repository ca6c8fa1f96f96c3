#!/usr/bin/env bash
# Hostile input through the real binary, table-driven: every case must end within its timeout
# (a hang is a failure), with the expected exit code (2: bad input, 3: a run that went
# non-finite, 1: the system refused) and a message on stderr naming the problem.
#
#   tests/cli/rejections.sh path/to/empowered [scratch dir]
set -uo pipefail
bin="$(realpath "$1")"
work="${2:-$(mktemp -d)}"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail=0
count=0

# expect CODE NEEDLE -- ARGS...   (the command runs under `timeout 20`)
expect() {
  local code="$1" needle="$2"
  shift 3
  count=$((count + 1))
  local start=$SECONDS
  timeout 20 "$bin" "$@" >out.txt 2>err.txt
  local got=$?
  local took=$((SECONDS - start))
  if [[ $got -eq 124 ]]; then
    echo "FAIL (hang, killed after 20 s): $*"
    fail=1
  elif [[ $got -ne $code ]]; then
    echo "FAIL (exit $got, expected $code): $*"
    sed 's/^/    /' err.txt | head -5
    fail=1
  elif ! grep -qiF -- "$needle" err.txt; then
    echo "FAIL (no '$needle' in the message): $*"
    sed 's/^/    /' err.txt | head -5
    fail=1
  elif [[ $took -gt 10 ]]; then
    echo "FAIL (took $took s, a check that should come before the work): $*"
    fail=1
  fi
}

preset() {  # preset NAME JSON
  printf '%s' "$2" >"$1.json"
}

small=(--iterations 2 --samples 8 --trials 1 --threads 1)

# --- flags: integers are not wrapped, numbers are decimal and finite, counts are capped
expect 2 "'iterations'" -- run --iterations 4294967298 --out r
expect 2 "'samples'" -- run --samples 4294967306 --out r
expect 2 "--iterations" -- run --iterations 2.5 --out r
expect 2 "--seed" -- run --seed -1 --out r
expect 2 "--seed" -- run --seed 18446744073709551616 --out r
expect 2 "--seed" -- run --seed 0x10 --out r
expect 2 "'threads'" -- run --threads -5 --out r
expect 2 "'threads'" -- run --threads 0 --out r
expect 2 "'threads'" -- run --threads 1000 --out r
expect 2 "'threads'" -- run --threads 100000 --out r
expect 2 "'samples'" -- run --samples 2 --out r
expect 2 "'trials'" -- run --trials 100000 --out r
expect 2 "--epsilon" -- run --epsilon 1e999 --out r
expect 2 "--epsilon" -- run --epsilon nan --out r
expect 2 "--beta" -- run --beta inf --out r
expect 2 "log(samples)" -- run --epsilon 3 --samples 10 --out r
expect 2 "'epsilon'" -- run --algo more --epsilon 1e6 --out r
expect 2 "'beta'" -- run --beta 1e308 --out r
expect 2 "'beta'" -- run --beta -1 --out r
expect 2 "'epsilon'" -- run --epsilon -1 --out r
expect 2 "'epsilon'" -- run --epsilon 0 --out r
expect 2 "unknown task" -- run --task juggling --out r
expect 2 "unknown algorithm" -- run --algo bogus --out r
expect 2 "outcome space" -- run --outcome elbow --out r
expect 2 "--out" -- run "${small[@]}"
expect 2 "bogus" -- bench --only bogus
expect 2 "--threads" -- bench --threads 100000
expect 2 "bad size" -- export --run r --out x.png --size 4294967312x720
expect 2 "bad size" -- export --run r --out x.png --size 100x0
expect 2 "bad size" -- export --run r --out x.png --size 1e3x720
expect 2 "bad size" -- export --run r --out x.png --size 1280x720x3
expect 2 "--msaa" -- export --run r --out x.png --msaa 3
expect 2 "--msaa" -- export --run r --out x.png --msaa -4294967292
expect 2 "bad size" -- gui --size 100000x100000
expect 2 "bad size" -- gui --size 200x100
expect 2 "'threads'" -- gui --threads 100000
expect 2 "--rate-cap" -- gui --rate-cap nan

# --- presets: files are bounded, JSON objects, keys known, every number in its range
preset null 'null'
preset array '[1, 2]'
preset eps '{"epsilon": 1e999}'
preset bigint '{"iterations": 4294967298}'
preset unknown '{"epsilonn": 0.5}'
preset seedneg '{"seed": -1}'
preset seedfrac '{"seed": 1.5}'
preset links '{"task_options": {"links": 4294967299}}'
preset linklen '{"task_options": {"link_length": 1e308}}'
preset dtbig '{"task_options": {"dt": 1e308}}'
preset dttiny '{"task_options": {"dt": 1e-320}}'
preset dcost '{"task_options": {"distance_cost": 1e308}}'
preset zone '{"task_options": {"zone_cells": 100000}}'
preset basis '{"task_options": {"basis": 100000000}}'
preset steps '{"task_options": {"steps": 2000000000}}'
preset radius '{"task_options": {"obstacles": [{"center": [1, 1], "radius": 1e308}]}}'
preset target '{"task_options": {"target": [1e308, 0]}}'
preset ttmass '{"task": "table-tennis", "task_options": {"ball_mass": 1e-320}}'
preset ttdt '{"task": "table-tennis", "task_options": {"dt": 1e308}}'
preset ttbasis '{"task": "table-tennis", "task_options": {"dmp_basis": 100000}}'
preset cells '{"cells_2d": 2}'
preset cells1 '{"cells_1d": 2}'
preset features '{"features": 100000}'
preset pool '{"more_pool": 1000000000}'
preset h0 '{"algorithm": "more", "more_h0": 1e308}'
preset margin '{"domain_margin": 1e308}'
preset gamma '{"more_gamma": 2}'
preset wml '{"wml_regularization": "lots"}'
preset malformed '{"beta": 1,'
preset nanword '{"beta": NaN}'
mkdir -p dirpreset
{
  printf '{"task_options": {"obstacles": ['
  for i in $(seq 1 200); do printf '{"center": [2, 0], "radius": 0.5},'; done
  printf '{"center": [2, 0], "radius": 0.5}]}}'
} >obstacles.json
head -c 6000000 /dev/zero | tr '\0' ' ' >huge.json
expect 2 "must be a JSON object" -- run --preset null.json --out r
expect 2 "must be a JSON object" -- run --preset array.json --out r
expect 2 "eps.json" -- run --preset eps.json --out r
expect 2 "'iterations'" -- run --preset bigint.json --out r
expect 2 "not a known option" -- run --preset unknown.json --out r
expect 2 "'seed'" -- run --preset seedneg.json --out r
expect 2 "'seed'" -- run --preset seedfrac.json --out r
expect 2 "'links'" -- run --preset links.json --out r
expect 2 "'link_length'" -- run --preset linklen.json --out r
expect 2 "'dt'" -- run --preset dtbig.json --out r
expect 2 "'dt'" -- run --preset dttiny.json --out r
expect 2 "'distance_cost'" -- run --preset dcost.json --out r
expect 2 "'zone_cells'" -- run --preset zone.json --out r
expect 2 "'basis'" -- run --preset basis.json --out r
expect 2 "'steps'" -- run --preset steps.json --out r
expect 2 "'radius'" -- run --preset radius.json --out r
expect 2 "'target'" -- run --preset target.json --out r
expect 2 "'obstacles'" -- run --preset obstacles.json --out r
expect 2 "'ball_mass'" -- run --preset ttmass.json --out r
# A preset of options without a task is read for the task of the flags, not for the default one.
preset ttmassnotask '{"task_options": {"ball_mass": 1e-320}}'
expect 2 "'ball_mass' must be" -- run --task table-tennis --preset ttmassnotask.json --out r
expect 2 "'dt'" -- run --preset ttdt.json --out r
expect 2 "'dmp_basis'" -- run --preset ttbasis.json --out r
expect 2 "'cells_2d'" -- run --preset cells.json --out r
expect 2 "'cells_1d'" -- run --preset cells1.json --out r
expect 2 "'features'" -- run --preset features.json --out r
expect 2 "'more_pool'" -- run --preset pool.json --out r
expect 2 "'more_h0'" -- run --preset h0.json --out r
expect 2 "'domain_margin'" -- run --preset margin.json --out r
expect 2 "more_gamma" -- run --preset gamma.json --out r
expect 2 "wml_regularization" -- run --preset wml.json --out r
expect 2 "not valid JSON" -- run --preset malformed.json --out r
expect 2 "not valid JSON" -- run --preset nanword.json --out r
expect 2 "is a directory" -- run --preset dirpreset --out r
expect 2 "larger than the limit" -- run --preset /dev/zero --out r
expect 2 "larger than the limit" -- run --preset huge.json --out r
expect 2 "cannot read" -- run --preset missing.json --out r
expect 2 "'link_length'" -- gui --preset linklen.json

# --- table presets: labels, keys and every row checked before any row runs
preset collide '{"rows": [{"label": "Empowered beta=100"}, {"label": "Empowered beta 100"}]}'
preset nonascii '{"rows": [{"label": "\u00e9\u00e8"}, {"label": "\u00e0"}]}'
preset emptylabel '{"rows": [{"label": ""}]}'
preset title '{"title": 5, "rows": [{"label": "a"}]}'
preset norows '{"rows": []}'
preset badrow '{"base": {"iterations": 2}, "rows": [{"label": "a"}, {"label": "b", "config": {"beta": -1}}]}'
preset badrowopt '{"rows": [{"label": "a", "config": {"task_options": {"link_length": 1e308}}}]}'
preset x '{"base": {"iterations": 2, "samples": 8, "trials": 1}, "rows": [{"label": "a"}]}'
expect 2 "both make the folder" -- table --preset collide.json --out t
expect 2 "needs at least one" -- table --preset nonascii.json --out t
expect 2 "needs at least one" -- table --preset emptylabel.json --out t
expect 2 "'title'" -- table --preset title.json --out t
expect 2 "non-empty" -- table --preset norows.json --out t
expect 2 "rows[1]" -- table --preset badrow.json --out t
expect 2 "'link_length'" -- table --preset badrowopt.json --out t
expect 2 "--threads" -- table --preset x.json --threads 1000 --out t
expect 2 "--threads" -- table --preset x.json --threads -5 --out t
expect 2 "table preset" -- run --preset collide.json --out r
expect 2 "has no row" -- run --preset x.json --row zzz --out r

# --- output paths: checked before the work, nothing of the user's replaced
echo precious >notes.txt
mkdir -p userdir && echo precious >userdir/notes.txt
mkdir -p ro && chmod 555 ro
expect 2 "not a directory" -- run "${small[@]}" --out notes.txt
expect 2 "notes.txt" -- run "${small[@]}" --out userdir
expect 2 "current" -- run "${small[@]}" --out .
expect 2 "--out" -- run "${small[@]}" --out /proc/es_none/r
expect 2 "--dump" -- run "${small[@]}" --out r --dump no_such_dir/d.jsonl
expect 2 "--dump" -- run "${small[@]}" --out r --dump userdir
expect 2 "notes.txt" -- table --preset x.json --out userdir
if [[ $(id -u) -ne 0 ]]; then expect 2 "--out" -- run "${small[@]}" --out ro/r; fi
[[ -f notes.txt && -f userdir/notes.txt ]] || { echo "FAIL: a user's file was removed"; fail=1; }

# --- run directories: parsed strictly and checked against each other
two=(--iterations 2 --samples 8 --trials 2 --threads 1)
"$bin" run "${two[@]}" --out good >/dev/null 2>&1 || { echo "FAIL: a good run failed"; fail=1; }
"$bin" run "${two[@]}" --seed 2 --out other >/dev/null 2>&1 || { echo "FAIL: a good run failed"; fail=1; }
broken() {  # broken NAME: a copy of the good run directory to break
  rm -rf "$1" && cp -r good "$1"
}
broken badnum && sed -i '2s/^\([^,]*,[^,]*,[^,]*\),/\1abc,/' badnum/curves.csv
broken headeronly && head -1 good/curves.csv >headeronly/curves.csv
broken extracol && sed -i '3s/$/,1/' extracol/curves.csv
broken nanrow && sed -i '3s/,[^,]*$/,nan/' nanrow/curves.csv
broken order && { sed -n 1p good/curves.csv; sed -n 3p good/curves.csv; sed -n 2p good/curves.csv; sed -n '4,$p' good/curves.csv; } >order/curves.csv
broken mixed && cp other/curves.csv mixed/curves.csv
broken mixedsamples && cp other/samples.json mixedsamples/samples.json
broken nosamples && rm nosamples/samples.json
broken samplescount && sed -i 's/"samples": 8/"samples": 9/' samplescount/summary.json
broken outcomedim && sed -i 's/"outcome_space":"middle-joint"/"outcome_space":"middle-joint-zone"/; s/"outcome": "middle-joint"/"outcome": "middle-joint-zone"/' outcomedim/summary.json outcomedim/samples.json
broken trials && sed -i 's/"trials": 2/"trials": 3/' trials/summary.json
broken badjson && printf '{"config": ' >badjson/summary.json
expect 2 "does not exist" -- export --run missing_run --out x.png
expect 2 "bad number" -- export --run badnum --out x.png
expect 2 "rows" -- export --run headeronly --out x.png
expect 2 "values for" -- export --run extracol --out x.png
expect 2 "bad number 'nan'" -- export --run nanrow --out x.png
expect 2 "expected trial" -- export --run order --out x.png
expect 2 "disagree" -- export --run mixed --out x.png
expect 2 "different runs" -- export --run mixedsamples --out x.png
expect 2 "cannot read" -- export --run nosamples --out x.png
expect 2 "must have 9 rows" -- export --run samplescount --out x.png
expect 2 "outcome" -- export --run outcomedim --out x.png
expect 2 "rows" -- export --run trials --out x.png
expect 2 "malformed JSON" -- export --run badjson --out x.png
expect 2 "keeps the samples of iterations" -- export --run good --iteration 99999 --out x.png
expect 2 "leave out --iteration" -- export --run good --frames --iteration 1 --out frames
expect 2 "curves view has none" -- export --run good --view curves --frames --out frames
mkdir -p userframes && echo "notes" >userframes/notes.txt
expect 2 "notes.txt" -- export --run good --frames --out userframes
broken recordedorder && python3 - recordedorder/samples.json <<'PY'
import json, sys
p = sys.argv[1]; s = json.load(open(p)); r = s["trials"][0]["recorded"]; r[0], r[1] = r[1], r[0]; json.dump(s, open(p, "w"))
PY
expect 2 "recorded[1]: 'iteration' must be an integer after" -- export --run recordedorder --out x.png
expect 2 "bad number" -- figures --run good --run badnum --out figs
expect 2 "disagree" -- figures --run mixed --out figs
[[ ! -e figs ]] || { echo "FAIL: figures wrote files for a broken run"; fail=1; }
expect 2 "--out" -- export --run good --out no_such_dir/x.png
expect 2 "--out" -- figures --run good --out /proc/es_none/figs

# --- a run whose numbers go non-finite stops, names the iteration, writes nothing (exit 3)
preset collapse '{"iterations": 3, "samples": 8, "trials": 1, "threads": 1,
  "task_options": {"middle_joint_lo": [100, 100], "middle_joint_hi": [100.01, 100.01]}}'
expect 3 "iteration 0" -- run --preset collapse.json --out collapsed
[[ ! -e collapsed ]] || { echo "FAIL: a non-finite run wrote its directory"; fail=1; }

# --- threads that the system will not start: a clear error within seconds, not a hang
if [[ $(id -u) -eq 0 ]] && command -v setpriv >/dev/null; then
  as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups)
  own=$(ps -L -u 65534 --no-headers 2>/dev/null | wc -l)
else
  as_user=()
  own=$(ps -L -u "$(id -u)" --no-headers | wc -l)
fi
chmod 777 "$work"
count=$((count + 1))
(
  ulimit -u $((own + 40)) || exit 99
  exec timeout 20 "${as_user[@]}" "$bin" run --iterations 2 --samples 8 --trials 1 --threads 200 --out "$work/threads"
) >out.txt 2>err.txt
got=$?
if [[ $got -eq 99 ]]; then
  echo "note: cannot lower ulimit -u here; the thread-start failure is covered by ThreadPool's unit test"
elif [[ $got -ne 1 ]] || ! grep -q "cannot start worker thread" err.txt; then
  echo "FAIL (exit $got, expected 1 and 'cannot start worker thread') under ulimit -u"
  sed 's/^/    /' err.txt | head -5
  fail=1
fi

echo "$count cases"
[[ $fail -eq 0 ]] && echo "all rejected as expected"
exit $fail
