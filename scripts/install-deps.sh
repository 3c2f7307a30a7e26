#!/usr/bin/env bash
# Installs the Debian packages Gnomon builds and tests with (Debian 12, as root or with sudo).
# Does nothing when they are all present, so it is cheap to call from every script.
set -euo pipefail
packages=(build-essential cmake libsundials-dev libeigen3-dev libsuitesparse-dev libxml2-dev
          libboost-program-options-dev libgtest-dev libbenchmark-dev gnuplot-nox
          libkml-dev libfmt-dev libqhull-dev libhdf5-dev libopenmpi-dev openmpi-bin python3-h5py
          chromium clang-format-14 clang-tidy-14 python3
          python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest
          python3-matplotlib python3-pandas)
missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "installing: ${missing[*]}"
sudo=""
[ "$(id -u)" -ne 0 ] && sudo=sudo
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
