#!/usr/bin/env bash
# Installs, builds and runs the main job on the built-in default input (README quick start).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/hexsmooth smooth -o hexsmooth-demo.vtu --histogram-svg hexsmooth-demo.svg --checksum
