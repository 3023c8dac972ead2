#!/usr/bin/env bash
# Installs the Debian packages gaitsweep needs to build, test and run.
# Idempotent: on a machine that already has them it only checks and returns.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libbullet-dev          # physics (double precision via bullet-float64)
  liburdfdom-dev         # URDF parsing
  libtinyxml-dev         # the XML parser urdfdom uses; our own checks of a URDF's values
  libeigen3-dev          # linear algebra for gaits/
  libtbb-dev             # job scheduler
  nlohmann-json3-dev     # JSON specs and results
  libboost-dev           # Boost.Math's Student t quantiles (the search's validation intervals), header-only
  libcli11-dev           # command line
  libgtest-dev           # unit tests
  libbenchmark-dev       # micro-benchmarks
  libplplot-dev          # plots (PLplot C++ API)
  plplot-driver-cairo    # PLplot's PNG driver
  libmujoco-dev          # the optional MuJoCo peer of `gaitsweep bench --peer mujoco`
  clang libclang-rt-14-dev  # .ci/sanitize.sh: the ASan + UBSan build and the libFuzzer targets
  libjs-three            # three.js (MIT), embedded at build time in the 3D replay page
  chromium               # headless browser for the tests of the HTML pages
  libopenmpi-dev openmpi-bin  # the MPI executor (gaitsweep search --mpi) and its tests
  slurm-wlm munge        # .ci/slurm-test.sh: a single-node Slurm for the array-job and MPI recipes
  libtorch-dev           # the learners of gaitsweep train (PPO), in the gaitsweep-train executable
  libopenblas-dev        # the BLAS under LibTorch, chosen explicitly (and pinned to one thread by gaitsweep-train)
  python3-dev pybind11-dev python3-pybind11  # the Python module (python/): `import gaitsweep`
  pybind11-json-dev      # nlohmann::json <-> Python objects in the bindings
  python3-numpy          # the module's arrays (traces, observations, actions)
  python3-pytest         # the module's tests, run by ctest
  python3-optuna         # Optuna's samplers beside ours in bench --suite search, and the Optuna example
  python3-matplotlib     # the plotting example
  python3-venv python3-pip python3-setuptools python3-wheel  # `pip install ./python` into a venv, and its test
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi

echo "installing: ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
