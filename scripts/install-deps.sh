#!/usr/bin/env bash
# Installs exactly the Debian packages sph2d builds against (as root; safe to run again).
set -euo pipefail

packages=(
  build-essential cmake        # compiler and build system
  libeigen3-dev                # small fixed-size linear algebra
  libomp-dev                   # OpenMP runtime (GCC brings its own libgomp; kept for clang builds)
  libvtk9-dev                  # .vtp/.pvd output for ParaView, PNG writer
  libjsoncpp-dev               # summary.json
  libyaml-cpp-dev              # scene files
  libcli11-dev                 # command line
  libgtest-dev                 # unit tests
  libbenchmark-dev             # benchmarks
  gnuplot-nox                  # validation plots (scripts/plot_validation.sh)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present"
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing ${missing[*]}; run as root (sudo $0)" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
