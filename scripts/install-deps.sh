#!/usr/bin/env bash
# Installs the Debian packages ibdem needs to build, test and post-process (run as root).
# The viewers are for the tests of the run report in a headless browser and of the ParaView
# state (ctest Python.ReportInBrowser, Python.ParaViewState; both skip without them): chromium
# and paraview, installed without their recommended packages, and ParaView's Python
# (python3-paraview, with pvpython), which conflicts with python3-vtk9 (the VTK reader of the
# output tests), so it is unpacked into /opt/ibdem-pvpython instead of installed
# (python/ibdem/paraview.py, find_pvpython).
set -euo pipefail
pkgs=(cmake g++ make libgtest-dev libgmock-dev libbenchmark-dev libtomlplusplus-dev libcli11-dev
      python3-vtk9 python3-numpy python3-matplotlib)
viewers=(chromium paraview)
pvpython=/opt/ibdem-pvpython/usr/bin/pvpython
missing=()
for p in "${pkgs[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
missing_viewers=()
for p in "${viewers[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing_viewers+=("$p")
done
if [ ${#missing[@]} -gt 0 ] || [ ${#missing_viewers[@]} -gt 0 ] || [ ! -x "$pvpython" ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  if [ ${#missing[@]} -gt 0 ]; then
    apt-get install -y -qq "${missing[@]}"
  fi
  if [ ${#missing_viewers[@]} -gt 0 ]; then
    apt-get install -y -qq --no-install-recommends "${missing_viewers[@]}"
  fi
  if [ ! -x "$pvpython" ]; then
    tmp=$(mktemp -d)
    chmod 755 "$tmp"  # apt downloads as _apt
    (cd "$tmp" && apt-get download -qq python3-paraview)
    mkdir -p /opt/ibdem-pvpython
    dpkg-deb -x "$tmp"/python3-paraview_*.deb /opt/ibdem-pvpython
    rm -rf "$tmp"
  fi
fi
