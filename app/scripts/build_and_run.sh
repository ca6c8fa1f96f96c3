#!/usr/bin/env bash
# Installs what is missing, builds the Release tree and launches the tool.
# Extra arguments go to `empowered` (e.g. `table --preset ... --out ...`).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
"$root/app/scripts/install_deps.sh"
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$root/build" --target empowered
if [ $# -gt 0 ]; then
  exec "$root/build/app/empowered" "$@"
fi
# Without a display there is no window to open: run the headless Table I demo instead.
if [ -z "${DISPLAY:-}" ] || [ ! -e "$root/ui/studio" ]; then
  echo "no DISPLAY: running the headless Table I demo (the app, \`empowered gui\`, needs a display)" >&2
  cd "$root"
  exec "$root/build/app/empowered" table --preset assets/presets/reacher_table1.json --out out/table1
fi
# With a display: the interactive app (`empowered` with no arguments = `empowered gui`).
exec "$root/build/app/empowered"
