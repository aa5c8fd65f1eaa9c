#!/usr/bin/env bash
# One command: install what is missing, build with warnings as errors, plan the
# shipped indoor room, and run the whole test suite:
#   1. unit, CLI, shipped-map, drive, ROS and Python tests, and the find_package consumer
#      (Release), then the Python module as `pip install` builds it, tested from outside
#      the tree, and the WebAssembly page in headless Chromium (scripts/test-web.sh);
#   2. every GoogleTest test (labels unit, suite, cli, ompl, drive) under AddressSanitizer and
#      UndefinedBehaviorSanitizer;
#   3. a short libFuzzer run on the map parser (clang);
#   4. the CLI tests (label cli) of a build without cairo;
#   5. a smoke run of every benchmark (success counters checked) and a clang-format check.
# It fails when the OMPL, firmware, Python, drive or ROS tests did not run
# (scripts/check-required-tests.py).
# Options: --long-fuzz SECONDS  fuzz for longer than the default 20 s.
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"

fuzz_seconds=20
while (($#)); do
  case "$1" in
    --long-fuzz) fuzz_seconds="$2"; shift 2 ;;
    *) echo "run-tests: unknown option $1" >&2; exit 2 ;;
  esac
done
jobs="$(nproc)"

scripts/install-deps.sh --test

echo "== release build"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHOMOTOPATH_WERROR=ON -DHOMOTOPATH_BUILD_TESTS=ON \
  -DHOMOTOPATH_BUILD_BENCH=ON -DHOMOTOPATH_BUILD_CLI=ON
cmake --build build -j"$jobs"
mkdir -p out
build/bin/homotopath plan maps/indoor-room.json -o out/indoor-room.result.json --png out/indoor-room.png
(cd build && ctest --output-on-failure -j"$jobs" --output-junit ctest-junit.xml)
# The OMPL and firmware tests must have run: a missing dependency fails CI, not a skip.
scripts/check-required-tests.py build/ctest-junit.xml ompl embedded python drive ros

echo "== the Python module as pip installs it from the clone, tested outside the tree"
rm -rf build-venv && /usr/bin/python3 -m venv --system-site-packages build-venv
HOMOTOPATH_PIP_BUILD_DIR="$root/build-pip" build-venv/bin/pip install --no-build-isolation .
(cd /tmp && HOMOTOPATH_CLI="$root/build/bin/homotopath" MPLBACKEND=Agg PYTHONDONTWRITEBYTECODE=1 \
  "$root/build-venv/bin/python" -m pytest -q -p no:cacheprovider "$root/python/tests")

echo "== the browser: the WebAssembly page in headless Chromium"
scripts/test-web.sh --native-build build

echo "== build without cairo (no pictures), the CLI tests"
cmake -S . -B build-nocairo -DCMAKE_BUILD_TYPE=Release -DHOMOTOPATH_WERROR=ON \
  -DHOMOTOPATH_WITH_CAIRO=OFF -DHOMOTOPATH_BUILD_BENCH=OFF -DHOMOTOPATH_BUILD_EMBEDDED_TESTS=OFF \
  -DHOMOTOPATH_BUILD_EXAMPLES=OFF
cmake --build build-nocairo -j"$jobs" --target homotopath_cli homotopath_cli_tests
(cd build-nocairo && ctest --output-on-failure -j"$jobs" -L '^cli$')

echo "== sanitizers (address, undefined)"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHOMOTOPATH_WERROR=ON \
  -DHOMOTOPATH_SANITIZE=address,undefined -DHOMOTOPATH_BUILD_BENCH=OFF
cmake --build build-asan -j"$jobs"
(cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  LSAN_OPTIONS=suppressions="$root/tests/lsan.supp" \
  ctest --output-on-failure -j"$jobs" -L '^(unit|suite|cli|ompl|drive)$' -LE '^(export|comparison)$')

echo "== fuzzing the map and grid parsers for ${fuzz_seconds} s each"
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DHOMOTOPATH_BUILD_FUZZ=ON -DHOMOTOPATH_BUILD_TESTS=ON -DHOMOTOPATH_BUILD_BENCH=OFF \
  -DHOMOTOPATH_BUILD_CLI=OFF -DHOMOTOPATH_FUZZ_SECONDS="$fuzz_seconds"
cmake --build build-fuzz -j"$jobs" --target fuzz_map_parser fuzz_grid_parser
(cd build-fuzz && ctest --output-on-failure -L fuzz)

echo "== benchmark smoke run (every benchmark, minimal time, success counters checked)"
scripts/check-bench-smoke.py build/bin/homotopath_bench

echo "== clang-format"
git ls-files '*.cpp' '*.hpp' | xargs clang-format --dry-run -Werror

echo "run-tests: all passed"
