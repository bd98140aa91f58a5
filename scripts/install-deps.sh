#!/usr/bin/env bash
# Installs the Debian packages pidail needs, and only those that are missing.
# Safe to run again: a second run with everything present installs nothing and
# does not touch the network.
#
#   scripts/install-deps.sh            build + test dependencies, and
#                                      matplotlib for the demo's plots
#                                      (and Debian's cargo when no cargo
#                                      is installed)
#   scripts/install-deps.sh --extras   also the Python stacks the comparison
#                                      scripts use (scikit-learn, fastcluster,
#                                      PyTorch)
set -euo pipefail

build_and_test=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev liblapacke-dev libopenblas-dev
  libbox2d-dev libode-dev
  libhdf5-dev libzip-dev zlib1g-dev libcairo2-dev
  nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev
  python3 python3-numpy python3-h5py python3-matplotlib
  python3-cffi python3-pycparser bindgen
  doxygen binutils abigail-tools  # abidiff: the ABI check against the last release
  libmujoco-dev  # only the MuJoCo comparison programs under tests/compare link it, never the library
)
extras=(python3-sklearn python3-fastcluster python3-torch)

wanted=("${build_and_test[@]}")
# The Rust binding's tests need cargo: a rustup toolchain where one is
# installed, else Debian's (Rust 1.63, which the crates support).
if ! command -v cargo >/dev/null 2>&1 && [ ! -x "${HOME:-/root}/.cargo/bin/cargo" ]; then
  wanted+=(cargo)
fi
for arg in "$@"; do
  case "$arg" in
    --extras) wanted+=("${extras[@]}") ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) echo "install-deps.sh: unknown argument '$arg' (expected --extras)" >&2; exit 2 ;;
  esac
done

missing=()
for pkg in "${wanted[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$pkg")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps.sh: all ${#wanted[@]} packages already installed"
  exit 0
fi

echo "install-deps.sh: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
