#!/usr/bin/env bash
# `empowered sweep` on the command line: bad presets exit with 2 and a message naming the problem,
# a plan grows by appended values keeping its points, status's exit code, SIGTERM (scancel) takes
# a running point's lock with it and leaves no partial point, the sbatch file.
source "$(dirname "$0")/sweep_lib.sh"
T="$WORK/cli"
rm -rf "$T"
mkdir -p "$T"

# expect_rejected MESSAGE ARGS...: exit code 2 and MESSAGE on stderr.
expect_rejected() {
  local message="$1"
  shift
  local rc=0
  "$EMP" "$@" >"$T/out" 2>"$T/err" || rc=$?
  [ "$rc" -eq 2 ] || fail "'$*' exited with $rc, not 2: $(cat "$T/err")"
  grep -qF -- "$message" "$T/err" || fail "'$*' did not say '$message': $(cat "$T/err")"
}
# A preset with the test preset's base and these axes.
preset_with_axes() {
  printf '{"base": {"task": "reacher", "iterations": 60, "samples": 16, "trials": 1, "seed": 3}, "axes": %s}\n' "$1" \
    >"$T/p.json"
}

preset_with_axes '{"betaa": [1, 2]}'
expect_rejected "'betaa' is not a configuration key" sweep plan --preset "$T/p.json" --out "$T/x"
preset_with_axes '{"beta": []}'
expect_rejected "axis 'beta' is empty" sweep plan --preset "$T/p.json" --out "$T/x"
preset_with_axes '{"beta": {"from": 0, "to": 100, "count": 3}}'
expect_rejected "a log-spaced range needs positive ends" sweep plan --preset "$T/p.json" --out "$T/x"
preset_with_axes '{"beta": {"from": 1, "to": 1e5, "count": 1000}, "epsilon": {"from": 0.1, "to": 1, "count": 101, "scale": "linear"}}'
expect_rejected "101000 points, over the cap of 100000" sweep plan --preset "$T/p.json" --out "$T/x"
echo '{"base": {}, "axes": {}, "rows": []}' >"$T/p.json"
expect_rejected "'rows' is not a sweep preset key" sweep plan --preset "$T/p.json" --out "$T/x"
[ ! -e "$T/x" ] || fail "a rejected preset left a sweep directory"
expect_rejected "has no plan.json" sweep run "$T/nowhere"
expect_rejected "has no plan.json" sweep status "$T/nowhere"

D="$T/sweep"
"$EMP" sweep plan --preset "$PRESET" --out "$D" >/dev/null
expect_rejected "--shard's K must be below N" sweep run "$D" --shard 3/3
expect_rejected "--shard must be K/N" sweep run "$D" --shard 3
expect_rejected "--time must be one of Slurm's formats" sweep slurm "$D" --time 2h

# A plan grows: append a beta and plan again into the same directory.
cp "$D/plan.json" "$T/plan.before"
sed 's/"beta": \[100, 1000\]/"beta": [100, 1000, 10000]/' "$PRESET" >"$T/grown.json"
"$EMP" sweep plan --preset "$T/grown.json" --out "$D" >"$T/out" || fail "planning the grown preset failed"
grep -q '8 points (4 settings).*6 kept, 2 added' "$T/out" || fail "unexpected plan output: $(cat "$T/out")"
# (the last point of the old plan gains a separating comma: compare the entries without it)
cmp <(grep '"id":[0-5],' "$T/plan.before" | sed 's/,$//') <(grep '"id":[0-5],' "$D/plan.json" | sed 's/,$//') ||
  fail "appending a beta changed points"
grep -q '"id":7,' "$D/plan.json" || fail "no point 7 after appending a beta"
expect_rejected "no longer gives 2 of the 8 points" sweep plan --preset "$PRESET" --out "$D"

rc=0
"$EMP" sweep status "$D" >"$T/out" || rc=$?
[ "$rc" -eq 1 ] || fail "status of an unrun sweep exited with $rc, not 1"
grep -q '8 points: 0 done, 0 running, 8 missing' "$T/out" || fail "status: $(cat "$T/out")"

# SIGTERM (what scancel sends) half way through point 2, an Empowered point: no lock, no point.
# The same plan with 5x the iterations (2-3 s a point): the test's 60 iterations last 0.5 s, and
# a loaded machine could finish one between seeing its lock and sending the signal.
L="$T/long"
sed 's/"iterations": 60,/"iterations": 300,/' "$T/grown.json" >"$T/long.json"
grep -q '"iterations": 300,' "$T/long.json" || fail "no iterations to lengthen in $T/grown.json"
"$EMP" sweep plan --preset "$T/long.json" --out "$L" >/dev/null
"$EMP" sweep run "$L" --shard 2/8 --threads 1 2>"$T/run.log" &
pid=$!
wait_for 60 lock_of "$L" 2 >/dev/null || fail "point 2 never started: $(cat "$T/run.log")"
"$EMP" sweep status "$L" >"$T/out" || true
grep -q '1 running' "$T/out" || fail "status did not see point 2 running: $(cat "$T/out")"
grep -q "running id 2 on $(hostname) (pid $pid)" "$T/out" || fail "status did not name the run: $(cat "$T/out")"
kill -TERM "$pid"
rc=0
wait "$pid" || rc=$?
[ "$rc" -eq 143 ] || fail "sweep run ended with $rc after SIGTERM, not 143 (killed by the signal)"
[ -z "$(lock_of "$L" 2)" ] || fail "SIGTERM left point 2's lock"
[ ! -e "$L/points/$(hash_of "$L" 2)" ] || fail "point 2 finished before SIGTERM: make it longer"
"$EMP" sweep status "$L" >"$T/out" || true
grep -q '8 points: 0 done, 0 running, 8 missing' "$T/out" || fail "status after SIGTERM: $(cat "$T/out")"
"$EMP" sweep run "$L" --shard 2/8 --threads 1 2>"$T/run.log" || fail "rerun of shard 2/8 failed"
[ -z "$(compgen -G "$L/points/.*")" ] || fail "the rerun left the killed run's temporary: $(ls -a "$L/points")"
[ -f "$L/points/$(hash_of "$L" 2)/summary.json" ] || fail "the rerun did not finish point 2"
grep -q '1/1 done' "$T/run.log" || fail "no progress: $(cat "$T/run.log")"
# Point 2 of the test's own plan, for the merge of a partial sweep below.
"$EMP" sweep run "$D" --shard 2/8 --threads 1 2>"$T/run.log" || fail "shard 2/8 of $D failed"

# Merge of a partial sweep: the rows there are, the missing ids listed.
"$EMP" sweep merge "$D" >"$T/out" 2>"$T/err" || fail "merge of a partial sweep failed"
grep -q 'merged 1 of 8 points' "$T/out" || fail "merge: $(cat "$T/out")"
grep -q 'missing ids: 0-1,3-7' "$T/err" || fail "merge did not list the missing ids: $(cat "$T/err")"
grep -q '"missing": \[' "$D/front.json" || fail "front.json has no missing list"
[ "$(wc -l <"$D/front.csv")" -eq 2 ] || fail "front.csv should hold the one finished point"

# The sbatch file.
"$EMP" sweep slurm "$D" --shards 3 --array-limit 2 --time 10:00 --partition debug >"$T/out"
grep -qx "sbatch $D/sweep.sbatch" "$T/out" || fail "slurm printed: $(cat "$T/out")"
for line in '#SBATCH --array=0-2%2' "#SBATCH --output=$D/logs/%A_%a.out" '#SBATCH --time=10:00' \
  '#SBATCH --partition=debug' "exec $EMP sweep run $D --shard \"\${SLURM_ARRAY_TASK_ID}/3\""; do
  grep -qF -- "$line" "$D/sweep.sbatch" || fail "sweep.sbatch lacks '$line'"
done
bash -n "$D/sweep.sbatch" || fail "sweep.sbatch is not valid bash"
[ -x "$D/sweep.sbatch" ] && [ -d "$D/logs" ] || fail "sweep.sbatch not executable or no logs directory"
expect_rejected "is more than the plan's 8 points" sweep slurm "$D" --shards 9
# A point is whole or absent: SIGKILL (the test hook ES_TEST_ABORT_AT of engine/core/atomic_file.hpp)
# at every fsync and rename of a one-point run, then a rerun: the point is finished and the killed
# run left nothing behind (no staging directory, no lock).
K="$T/killed"
printf '{"base": {"task": "reacher", "iterations": 3, "samples": 8, "trials": 1, "seed": 5}, "axes": {"algorithm": ["reps"], "seeds": 1}}\n' \
  >"$T/one.json"
"$EMP" sweep plan --preset "$T/one.json" --out "$K" >/dev/null
h="$(hash_of "$K" 0)"
kills=0
for point in fsync rename; do
  for k in $(seq 1 40); do
    rm -rf "$K/points" "$K/locks"
    rc=0
    (ES_TEST_ABORT_AT="$point:$k" "$EMP" sweep run "$K" --threads 1) >/dev/null 2>&1 || rc=$?
    [ "$rc" -eq 0 ] && break  # fewer than k such points: the run went through
    [ "$rc" -eq 137 ] || fail "killed at $point:$k: exit $rc, not 137"
    kills=$((kills + 1))
    if [ -e "$K/points/$h" ]; then
      for f in summary.json curves.csv samples.json point.json; do
        [ -s "$K/points/$h/$f" ] || fail "killed at $point:$k: point 0 is there without $f"
      done
    fi
    "$EMP" sweep run "$K" --threads 1 >/dev/null 2>&1 || fail "the rerun after a kill at $point:$k failed"
    "$EMP" sweep status "$K" >/dev/null || fail "not done after the rerun (killed at $point:$k)"
    [ -z "$(compgen -G "$K/points/.*[^.]")" ] || fail "killed at $point:$k, the rerun left: $(ls -a "$K/points")"
    [ -z "$(ls -A "$K/locks")" ] || fail "killed at $point:$k, the rerun left a lock: $(ls -A "$K/locks")"
  done
done
[ "$kills" -ge 6 ] || fail "only $kills kill points in a sweep run: is the ES_TEST_ABORT_AT hook gone?"
echo "PASS"
