#!/usr/bin/env bash
# Installs the Debian packages flexarm builds against, only those missing; quiet when all are there.
set -euo pipefail

packages=(
  cmake g++ make
  libeigen3-dev libboost-dev
  libsundials-dev
  catch2 libbenchmark-dev
  libcli11-dev libyaml-cpp-dev nlohmann-json3-dev
  gnuplot-nox
  coinor-libclp-dev
  pybind11-dev python3-dev python3-numpy python3-pytest  # the Python module (python/) and its tests
  clang libclang-rt-14-dev clang-tidy cppcheck  # scripts/check.sh: sanitizers, libFuzzer, static analysis
  gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm  # the firmware test (embedded/)
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "flexarm: installing ${missing[*]} (libsundials-dev can take a few minutes)" >&2
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq >/dev/null
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
