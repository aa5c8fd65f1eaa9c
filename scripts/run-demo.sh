#!/usr/bin/env bash
# One command: install what is missing, build, and plan the shipped indoor room,
# writing the result, the path and a picture to out/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHOMOTOPATH_BUILD_TESTS=OFF -DHOMOTOPATH_BUILD_BENCH=OFF
cmake --build build -j"$(nproc)"
mkdir -p out
build/bin/homotopath plan maps/indoor-room.json -o out/indoor-room.result.json \
  --csv out/indoor-room.path.csv --png out/indoor-room.png
echo "wrote out/indoor-room.result.json, out/indoor-room.path.csv and out/indoor-room.png"
