#!/usr/bin/env bash
# The whole test suite: installs what is missing, then
#   1. Release build of everything, all CTest tests (engine, session, UI goldens, app);
#   2. engine tests under AddressSanitizer + UndefinedBehaviorSanitizer;
#   3. the learning session's tests under ThreadSanitizer.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
jobs="${JOBS:-$(nproc)}"
"$root/app/scripts/install_deps.sh"

echo "== Release build and tests"
# ES_SIMD=baseline everywhere: the recorded numbers the tests compare against (seeded regression
# values, dual records, goldens) are baseline x86-64's (CMakeLists.txt, ES_SIMD).
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DES_SIMD=baseline
cmake --build "$root/build" -j "$jobs"
# Benchmarks (label bench) are measurements, not tests: run them with `ctest -L bench` or `empowered bench`.
# Soak runs (label soak, tests/soak/) take tens of minutes: `ctest --test-dir build -L soak`.
ctest --test-dir "$root/build" --output-on-failure -j "$jobs" -LE "bench|soak"

echo "== engine tests under ASan + UBSan"
# -O1 without debug info keeps the sanitizer builds short; Debug keeps Eigen's own assertions on
# (they catch aliasing and size errors that the sanitizers cannot see).
cmake -S "$root" -B "$root/build-asan" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O1 \
  -DES_ENGINE_ONLY=ON -DES_SANITIZE=address,undefined -DES_SIMD=baseline
cmake --build "$root/build-asan" -j "$jobs" --target es_engine_tests
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$root/build-asan" --output-on-failure -j "$jobs" -L engine

echo "== session tests under TSan"
cmake -S "$root" -B "$root/build-tsan" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O1 \
  -DES_ENGINE_ONLY=ON -DES_SANITIZE=thread -DES_SIMD=baseline
cmake --build "$root/build-tsan" -j "$jobs" --target es_session_tests
TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
  ctest --test-dir "$root/build-tsan" --output-on-failure -j "$jobs" -L session
