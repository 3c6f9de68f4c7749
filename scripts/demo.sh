#!/usr/bin/env bash
# Installs, builds and runs the main job on the built-in default input (README quick start):
# meshes the default part and smooths it, writing hexsmooth-demo.exo and hexsmooth-demo.vtu.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/hexsmooth mesh
