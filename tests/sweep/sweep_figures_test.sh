#!/usr/bin/env bash
# `empowered figures --sweep DIR`: fig_front.png of the merged reference sweep (6 points, the
# fixture of sweep_reference), its size, and bad input (not a directory, not a sweep, a sweep not
# merged, a damaged front.json, a front without a finished setting) refused with exit code 2.
source "$(dirname "$0")/sweep_lib.sh"
need_reference
T="$WORK/figures"
rm -rf "$T"
mkdir -p "$T"

expect_rejected() {
  local message="$1"
  shift
  local rc=0
  "$EMP" "$@" >"$T/out" 2>"$T/err" || rc=$?
  [ "$rc" -eq 2 ] || fail "'$*' exited with $rc, not 2: $(cat "$T/err")"
  grep -qF -- "$message" "$T/err" || fail "'$*' did not say '$message': $(cat "$T/err")"
}
# The width and height in a PNG's IHDR chunk.
png_size() {
  local w h
  w=$(od -An -tu1 -j16 -N4 "$1" | awk '{print $1 * 16777216 + $2 * 65536 + $3 * 256 + $4}')
  h=$(od -An -tu1 -j20 -N4 "$1" | awk '{print $1 * 16777216 + $2 * 65536 + $3 * 256 + $4}')
  echo "${w}x${h}"
}

"$EMP" figures --sweep "$REFERENCE/whole" --out "$T/figs" >"$T/out" 2>"$T/err" ||
  fail "figures --sweep failed: $(cat "$T/err")"
grep -qF "wrote $T/figs/fig_front.png" "$T/out" || fail "figures did not say it wrote fig_front.png: $(cat "$T/out")"
[ "$(head -c 8 "$T/figs/fig_front.png" | od -An -tx1 | tr -d ' ')" = "89504e470d0a1a0a" ] || fail "fig_front.png is not a PNG"
[ "$(png_size "$T/figs/fig_front.png")" = "1800x760" ] || fail "fig_front.png is $(png_size "$T/figs/fig_front.png")"
[ "$(ls "$T/figs")" = "fig_front.png" ] || fail "figures --sweep wrote more than fig_front.png: $(ls "$T/figs")"
# The same front gives the same pixels (a real sweep's figure, the golden's tolerance).
"$EMP" figures --sweep "$REFERENCE/whole" --out "$T/again" >/dev/null 2>&1 || fail "second figures --sweep failed"
"$EMP" compare "$T/figs/fig_front.png" "$T/again/fig_front.png" >/dev/null || fail "fig_front.png differs between two runs"

# Bad input: exit code 2 and a message naming the problem; nothing written.
expect_rejected "is not a directory" figures --sweep "$T/nowhere" --out "$T/bad"
mkdir -p "$T/empty_dir"
expect_rejected "is not a sweep directory (no plan.json" figures --sweep "$T/empty_dir" --out "$T/bad"
S="$T/unmerged"
"$EMP" sweep plan --preset "$PRESET" --out "$S" >/dev/null
expect_rejected "front.json' is missing: run \`empowered sweep merge" figures --sweep "$S" --out "$T/bad"
"$EMP" sweep merge "$S" >/dev/null 2>&1 || true  # nothing finished: a front of no settings
[ -f "$S/front.json" ] || fail "merging an unrun sweep wrote no front.json"
expect_rejected "has no finished setting (0 of 6 points done)" figures --sweep "$S" --out "$T/bad"
echo '{"format": "empowered-sweep-front", "settings": [' >"$S/front.json"
expect_rejected "front.json' is not valid JSON" figures --sweep "$S" --out "$T/bad"
echo '{"format": "something-else", "settings": []}' >"$S/front.json"
expect_rejected "is not a sweep front" figures --sweep "$S" --out "$T/bad"
expect_rejected "figures needs --run DIR (one or more) or --sweep DIR" figures --out "$T/bad"
[ ! -e "$T/bad/fig_front.png" ] || fail "a refused sweep left fig_front.png"
echo "OK: fig_front.png 1800x760, 7 bad inputs refused with exit code 2"
