#!/usr/bin/env bash
# Install every Debian 12 package KUBIR-Sim needs, idempotently:
# nothing is done when all are present; otherwise apt-get update once,
# then install only the missing ones. Run as root (or with sudo available).
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libmujoco-dev libeigen3-dev libosmesa6-dev libgl-dev
  libgtest-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  ffmpeg gnuplot-nox
  clang clang-format libclang-rt-14-dev ninja-build python3
  python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib python3-yaml
  slurm-wlm munge
  libpagmo-dev
  libglfw3-dev libx11-dev xvfb xauth xdotool
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    sudo_cmd=(sudo)
  else
    echo "install-deps: missing packages (${missing[*]}) and not root; run as root" >&2
    exit 1
  fi
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
