#!/usr/bin/env bash
# Installs every Debian package ecosim needs (idempotent: only missing packages are installed, with
# no prompts), then configures and builds one CMake preset (default: release).
#   tools/setup.sh [--with-torch] [release|debug|asan|fuzz]
# --with-torch also installs PyTorch for the deep-RL example (examples/dqn/README.md).
set -euo pipefail
cd "$(dirname "$0")/.."

with_torch=0
args=()
for a in "$@"; do
  if [ "$a" = "--with-torch" ]; then with_torch=1; else args+=("$a"); fi
done
set -- "${args[@]+"${args[@]}"}"

packages=(
  build-essential cmake git pkg-config        # tool chain
  sumo sumo-tools                              # SUMO 1.15: libsumo/libtraci, netconvert
  libeigen3-dev libyaml-cpp-dev libcli11-dev   # maps, configuration, command line
  libsqlite3-dev sqlite3                       # results
  libpugixml-dev                               # the .sumocfg read as XML (run identity)
  libgtest-dev libgmock-dev libbenchmark-dev   # tests and benchmarks
  clang-format                                 # style check in tools/test.sh
  clang libclang-rt-14-dev                     # tools/fuzz.sh: clang++ and libFuzzer (libclang_rt.fuzzer)
  zlib1g-dev                                   # CRC-32 of policy files
  python3-matplotlib                           # ecosim report, tools/plot_training.py
  slurm-wlm munge                              # tools/slurm (a one-node Slurm in the tests)
  openmpi-bin libopenmpi-dev                   # mpirun -np N ecosim eval|run
  xvfb xauth libpng-dev                        # sumo-gui replay test under a virtual display
  pybind11-dev python3-dev python3-numpy       # the Python module `ecosim` (src/python)
  python3-pip python3-setuptools python3-wheel # its wheel, built and installed without an index
  python3-venv                                 # the virtual environment it is installed in
  python3-pytest                               # its tests (tests/python)
)
if ((with_torch)); then
  # PyTorch for examples/dqn, with OpenBLAS: Debian's torch uses the libblas.so.3 alternative,
  # which without it is the reference BLAS (a DQN update 2-3 times slower, docs/performance.md).
  packages+=(python3-torch libopenblas0-pthread)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -q
  $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "setup: all ${#packages[@]} Debian packages already installed"
fi

preset="${1:-release}"
cmake --preset "$preset"
cmake --build --preset "$preset" -j "$(nproc)"
