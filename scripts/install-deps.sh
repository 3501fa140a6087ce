#!/usr/bin/env bash
# Installs the Debian 12 packages Brisa needs to build and test. Idempotent:
# packages already present are skipped, so a second run costs a dpkg query.
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libeigen3-dev          # core math
  libyaml-cpp-dev        # boat / scenario / task files (sim/io only)
  libcli11-dev           # CLI
  nlohmann-json3-dev     # JSON outputs
  libgeographiclib-dev   # GPS lat/lon
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-dev pybind11-dev python3-numpy python3-pytest   # Python module `brisa` for /usr/bin/python3
  python3-matplotlib     # figures of `brisa validate` (brisa.plots)
  libtorch-dev libopenblas0-pthread   # agents: PPO / SAC (OpenBLAS: ~14x faster small matmuls than reference BLAS)
  python3-torch          # brisa.load_policy and the C++/Python policy check
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
