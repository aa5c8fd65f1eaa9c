#!/usr/bin/env bash
# Builds the planner as WebAssembly with Debian's emscripten (web/CMakeLists.txt) and
# assembles the page into a folder that any static server can serve:
#   scripts/build-web.sh [--out DIR] [--no-simd] [--exceptions wasm|js|none] [--jobs N]
#   cd build-web/site && python3 -m http.server 8000   # then open http://localhost:8000/
# DIR defaults to build-web/site; the emscripten build tree is DIR/../wasm, with a
# suffix for the variants that only serve to measure (--no-simd, --exceptions js|none;
# web/CMakeLists.txt says what they change).
# Needs: emscripten (em++ 3.1.6 from Debian: its system libraries come prebuilt in
# /usr/share/emscripten/cache, so nothing of emscripten's is compiled here) and
# nlohmann-json3-dev.
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"

out="$root/build-web/site"
simd=ON
exceptions=wasm
jobs="$(nproc)"
while (($#)); do
  case "$1" in
    --out) out="$(realpath -m "$2")"; shift 2 ;;
    --no-simd) simd=OFF; shift ;;
    --exceptions) exceptions="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    *) echo "build-web: unknown option $1" >&2; exit 2 ;;
  esac
done

if ! command -v emcmake >/dev/null || ! command -v em++ >/dev/null; then
  echo "build-web: emscripten is missing (Debian: apt-get install emscripten)" >&2
  exit 1
fi
# Emscripten's JS optimiser needs acorn, which Debian installs as a node module under
# /usr/share/nodejs, outside node's default search path.
export NODE_PATH="${NODE_PATH:+$NODE_PATH:}/usr/share/nodejs"

wasm_build="$(dirname "$out")/wasm"
[[ "$simd" == ON ]] || wasm_build+="-nosimd"
[[ "$exceptions" == wasm ]] || wasm_build+="-eh-$exceptions"

mkdir -p "$(dirname "$wasm_build")"
echo "== build-web: emscripten $(em++ --version | head -1 | sed 's/.*) //')"
emcmake cmake -S web -B "$wasm_build" -DCMAKE_BUILD_TYPE=Release -DHOMOTOPATH_WERROR=ON \
  -DHOMOTOPATH_WEB_SIMD="$simd" -DHOMOTOPATH_WEB_EXCEPTIONS="$exceptions" >"$wasm_build.configure.log" 2>&1 ||
  { cat "$wasm_build.configure.log" >&2; exit 1; }
cmake --build "$wasm_build" -j"$jobs"

echo "== build-web: assembling $out"
rm -rf "$out"
mkdir -p "$out/maps"
cp web/index.html web/app.js web/style.css "$out/"
cp "$wasm_build/homotopath.js" "$wasm_build/homotopath.wasm" "$out/"
cp maps/*.json "$out/maps/"
# The shipped maps the page offers, in name order.
(cd maps && ls -1 *.json) | python3 -c 'import json, sys; print(json.dumps([l.strip() for l in sys.stdin if l.strip()]))' \
  >"$out/maps/index.json"
echo "build-web: $(du -h "$out/homotopath.wasm" | cut -f1) of WebAssembly; serve with:"
echo "  cd ${out#"$root"/} && python3 -m http.server 8000"
