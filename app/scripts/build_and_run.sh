#!/usr/bin/env bash
# Installs what is missing, builds the Release tree and launches the tool.
# Extra arguments go to `empowered` (e.g. `table --preset ... --out ...`). ES_SIMD=x86-64-v3 builds
# for AVX2 and FMA (the Empowered update about twice as fast; README, "Performance") in its own
# tree, build-x86-64-v3/, so that the tests' baseline tree is not rebuilt each time.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
"$root/app/scripts/install_deps.sh"
simd="${ES_SIMD:-baseline}"
build="$root/build"
[ "$simd" = baseline ] || build="$root/build-$simd"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DES_SIMD="$simd"
cmake --build "$build" --target empowered
if [ $# -gt 0 ]; then
  exec "$build/app/empowered" "$@"
fi
# Without a display there is no window to open: run the headless Table I demo instead.
if [ -z "${DISPLAY:-}" ] || [ ! -e "$root/ui/studio" ]; then
  echo "no DISPLAY: running the headless Table I demo (the app, \`empowered gui\`, needs a display)" >&2
  cd "$root"
  exec "$build/app/empowered" table --preset assets/presets/reacher_table1.json --out out/table1
fi
# With a display: the interactive app (`empowered` with no arguments = `empowered gui`).
exec "$build/app/empowered"
