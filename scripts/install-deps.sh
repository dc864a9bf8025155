#!/usr/bin/env bash
# Installs exactly the Debian packages sph2d builds against. Safe to run again: it installs only
# what is missing, as root or through sudo.
set -euo pipefail

packages=(
  build-essential cmake        # compiler and build system
  libeigen3-dev                # small dense linear algebra
  libomp-dev                   # OpenMP runtime (GCC brings its own libgomp; kept for clang builds)
  libvtk9-dev                  # .vtp/.pvd output for ParaView, PNG writer, text on pictures
  libgif-dev                   # the run's movie (animated GIF)
  libjsoncpp-dev               # summary.json
  libyaml-cpp-dev              # scene files
  libcli11-dev                 # command line
  libgtest-dev                 # unit tests
  libbenchmark-dev             # benchmarks
  libopenmpi-dev openmpi-bin   # the run over processes (mpirun -np N sph run: -DSPH_MPI=ON)
  libtrilinos-zoltan-dev       # its partition of the plane (Zoltan's recursive coordinate bisection)
  gnuplot-nox                  # the plots every run draws (diagnostics.png, front.png, ...)
  clang libclang-rt-14-dev     # the fuzzers (scripts/fuzz.sh: libFuzzer, AddressSanitizer)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present"
  exit 0
fi
as_root=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: missing ${missing[*]}; run this script as root" >&2; exit 1; }
  as_root=(sudo)
fi
echo "install-deps: installing ${missing[*]}"
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
