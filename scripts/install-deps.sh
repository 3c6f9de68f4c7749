#!/usr/bin/env bash
# Installs every system package hexsmooth needs to build, test and benchmark, from Debian's archive.
# Idempotent and quiet when everything is present; run as root (or with sudo available).
set -euo pipefail

packages=(
  g++ cmake make            # toolchain
  libcli11-dev              # command line parsing
  libgtest-dev              # tests
  libbenchmark-dev          # bench/
  ocl-icd-opencl-dev opencl-clhpp-headers   # OpenCL loader, headers, C++ bindings
  pocl-opencl-icd           # the OpenCL CPU device the tests run on
  nlohmann-json3-dev        # geometry specs
  libexodusii-dev           # Exodus II meshes
  libmetis-dev              # graph partitions for distributed runs
  libpugixml-dev zlib1g-dev # reading .vtu (VTK XML, zlib-compressed data)
  openmpi-bin libopenmpi-dev   # distributed runs (mpirun)
  python3-meshio python3-netcdf4   # a test opens our Exodus output in meshio (/usr/bin/python3)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
