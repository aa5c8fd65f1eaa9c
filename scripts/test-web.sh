#!/usr/bin/env bash
# Builds the page (scripts/build-web.sh) and the native CLI it is compared with, and
# runs the browser tests (web/test, node's test runner driving Debian's Chromium through
# playwright-core). Exits non-zero when a build or a test fails.
#   scripts/test-web.sh [--bench] [--check RATIO] [--native-build DIR]
# --bench      also runs the speed comparison (web/bench.mjs: the page's plan time against
#              the native one on every shipped map) and prints its table
# --check R    with --bench: fail when a warm plan in the page takes more than R x native
# Needs: emscripten, chromium, nodejs/npm (playwright-core from npm: `npm ci` in web/),
# and what the native build needs (scripts/install-deps.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"

bench=0
check=0
native_build="$root/build"
while (($#)); do
  case "$1" in
    --bench) bench=1; shift ;;
    --check) check="$2"; shift 2 ;;
    --native-build) native_build="$(realpath -m "$2")"; shift 2 ;;
    *) echo "test-web: unknown option $1" >&2; exit 2 ;;
  esac
done
jobs="$(nproc)"
for tool in node npm /usr/bin/chromium; do
  command -v "$tool" >/dev/null || { echo "test-web: $tool is missing" >&2; exit 1; }
done
export NODE_PATH="${NODE_PATH:+$NODE_PATH:}/usr/share/nodejs"
began=$SECONDS

echo "== test-web: the native CLI ($native_build)"
if [[ ! -f "$native_build/CMakeCache.txt" ]]; then
  cmake -S . -B "$native_build" -DCMAKE_BUILD_TYPE=Release -DHOMOTOPATH_WERROR=ON \
    -DHOMOTOPATH_BUILD_TESTS=OFF -DHOMOTOPATH_BUILD_BENCH=OFF -DHOMOTOPATH_BUILD_EXAMPLES=OFF \
    -DHOMOTOPATH_BUILD_EMBEDDED_TESTS=OFF -DHOMOTOPATH_BUILD_CLI=ON
fi
cmake --build "$native_build" -j"$jobs" --target homotopath_cli homotopath_io

echo "== test-web: the page"
scripts/build-web.sh --jobs "$jobs"

echo "== test-web: playwright-core (npm ci in web/)"
(cd web && npm ci --no-audit --no-fund --loglevel=error)

echo "== test-web: browser tests"
export HOMOTOPATH_CLI="$native_build/bin/homotopath"
export HOMOTOPATH_WEB_SITE="$root/build-web/site"
(cd web && node --test test/)

if ((bench)); then
  echo "== test-web: speed, page against native"
  # The page's API (web/src/web_api.cpp) compiled for the host against the native build,
  # with the flags of its libraries (Release: -O3 -DNDEBUG).
  c++ -std=c++17 -O3 -DNDEBUG -Wall -Wextra -Wpedantic -Wshadow -Werror \
    -Iinclude -Iadapters/io/include web/src/native_bench.cpp web/src/web_api.cpp \
    "$native_build/lib/libhomotopath_io.a" "$native_build/lib/libhomotopath.a" \
    "$native_build/lib/libhomotopath_core.a" -o build-web/homotopath-web-native
  bench_args=(--native "$root/build-web/homotopath-web-native")
  if [[ "$check" != 0 ]]; then bench_args+=(--check "$check"); fi
  node web/bench.mjs "${bench_args[@]}"
fi
echo "test-web: done in $((SECONDS - began)) s"
