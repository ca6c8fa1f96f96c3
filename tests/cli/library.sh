#!/usr/bin/env bash
# Skill libraries through the real binary: `library build` from a run, `select` (one target
# inside, one outside the reach, a batch), `rally` on a table tennis library, and the bad inputs
# of issue 14 (a missing or foreign library, a target of the wrong dimension, NaN, an empty
# library, a reacher library for a rally): exit code 2 with a message naming the problem.
#
#   tests/cli/library.sh path/to/empowered [scratch dir]
set -uo pipefail
bin="$(realpath "$1")"
work="${2:-$(mktemp -d)}"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail=0

check() {  # check DESCRIPTION COMMAND...: must succeed
  if ! "${@:2}" >out.txt 2>err.txt; then
    echo "FAIL: $1"
    sed 's/^/    /' err.txt | head -5
    fail=1
  fi
}
expect() {  # expect CODE NEEDLE -- ARGS...
  local code="$1" needle="$2"
  shift 3
  timeout 60 "$bin" "$@" >out.txt 2>err.txt
  local got=$?
  if [[ $got -ne $code ]]; then
    echo "FAIL (exit $got, expected $code): $*"
    sed 's/^/    /' err.txt | head -5
    fail=1
  elif ! grep -qiF -- "$needle" err.txt out.txt; then
    echo "FAIL (no '$needle' in the output): $*"
    sed 's/^/    /' err.txt | head -5
    fail=1
  fi
}

check "reacher run" "$bin" run --algo empowered --beta 1000 --iterations 6 --samples 12 --trials 1 --threads 2 \
  --keep-last 3 --out run
check "library build" "$bin" library build --run run --out lib.json --iterations 3
grep -q '"format": "empowered-skill-library"' lib.json || { echo "FAIL: lib.json has no format tag"; fail=1; }
skills=$(python3 -c 'import json; print(len(json.load(open("lib.json"))["skills"]["theta"]))')
[[ "$skills" == 36 ]] || { echo "FAIL: expected 36 skills (3 iterations x 12), got $skills"; fail=1; }

# One target: the mean of the library's outcomes is inside its reach.
inside=$(python3 -c '
import json; o = json.load(open("lib.json"))["skills"]["outcome"]
print("%.6f,%.6f" % (sum(p[0] for p in o) / len(o), sum(p[1] for p in o) / len(o)))')
check "select inside" "$bin" select --library lib.json --target "$inside" --out sel.json
python3 - <<'PY' || fail=1
import json
s = json.load(open("sel.json"))
assert s["inside_reach"] is True, s
assert s["rollouts"] == 1 and len(s["theta"]) == 30 and len(s["achieved"]) == 2, s
PY
expect 0 "outside the library's reach" -- select --library lib.json --target 100,100 --out far.json
python3 -c 'import json; s = json.load(open("far.json")); assert s["inside_reach"] is False and "message" in s' || {
  echo "FAIL: far.json"
  fail=1
}
check "select batch with refinement" "$bin" select --library lib.json --targets hull --count 4 --refine 8 --threads 2 \
  --out batch.json
python3 - <<'PY' || fail=1
import json
s = json.load(open("batch.json"))
assert s["count"] == 4 and len(s["results"]) == 4 and s["refine"] == 8, s.keys()
assert all(r["rollouts"] == 9 for r in s["results"])
assert s["distance"]["median"] <= s["distance"]["p90"]
PY
# The same seed gives the same batch, whatever the thread count.
check "select batch, 1 thread" "$bin" select --library lib.json --targets hull --count 4 --refine 8 --threads 1 \
  --out batch1.json
cmp -s batch.json batch1.json || { echo "FAIL: the batch depends on the thread count"; fail=1; }

# Bad input.
expect 2 "no-such.json" -- select --library no-such.json --target 1,1
expect 2 "not a skill library" -- select --library run/summary.json --target 1,1
expect 2 "coordinate" -- select --library lib.json --target 1,2,3
expect 2 "--target" -- select --library lib.json --target nan,1
expect 2 "--target" -- select --library lib.json --target 1,
expect 2 "either --target" -- select --library lib.json
expect 2 "--refine" -- select --library lib.json --target "$inside" --refine 2
expect 2 "'hull' or 'region'" -- select --library lib.json --targets everywhere
expect 2 "rollouts; at most" -- select --library lib.json --targets hull --count 100000 --refine 1000
python3 -c '
import json; l = json.load(open("lib.json"))
for k in ("theta", "outcome", "reward", "iteration"): l["skills"][k] = []
json.dump(l, open("empty.json", "w"))
l = json.load(open("lib.json")); l["version"] = 99; json.dump(l, open("v99.json", "w"))
l = json.load(open("lib.json")); l["skills"]["outcome"][0][0] = None; json.dump(l, open("null.json", "w"))'
expect 2 "no skills" -- select --library empty.json --target 1,1
expect 2 "version 99" -- select --library v99.json --target 1,1
expect 2 "outcome[0]" -- select --library null.json --target 1,1
expect 2 "table tennis library" -- rally --library lib.json --out rally
expect 2 "--out" -- library build --run run --out /proc/nope/lib.json
expect 2 "--iterations" -- library build --run run --out x.json --iterations 0

# A table tennis library and a short match.
check "table tennis run" "$bin" run --task table-tennis --algo empowered --beta 100 --iterations 3 --samples 10 \
  --trials 1 --threads 2 --out tt
check "table tennis library" "$bin" library build --run tt --out tt.json
check "rally" "$bin" rally --library tt.json --chooser adaptive --opponent nn --rallies 30 --out rally
python3 - <<'PY' || fail=1
import csv, json
s = json.load(open("rally/summary.json"))
rows = list(csv.DictReader(open("rally/rallies.csv")))
assert s["rallies"] == 30 and len(rows) == 30, s
won = sum(r["won"] == "1" for r in rows) / 30
assert abs(won - s["won"]) < 1e-12, (won, s["won"])
assert 0 <= s["won"] <= s["on_table"] <= 1
PY
expect 2 "unknown chooser" -- rally --library tt.json --chooser clever --out rally2
expect 2 "unknown opponent" -- rally --library tt.json --opponent psychic --out rally2
expect 2 "--rallies" -- rally --library tt.json --rallies 0 --out rally2
printf '{"opponent": {"speed": -1}}' >opp.json
expect 2 "speed" -- rally --library tt.json --opponent-preset opp.json --out rally2

[[ $fail -eq 0 ]] && echo "library, select and rally: all checks passed"
exit $fail
