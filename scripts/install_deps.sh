#!/usr/bin/env bash
# Installs every Debian 12 package fingergait builds, tests, fuzzes and benchmarks with
# (lld, the linker the build takes where it is there; ffmpeg for --video and its test; chromium, headless, for view.html's browser test
# (tests/figures/view_browser_test.cpp); clang and its runtime for the libFuzzer targets;
# clang-format for the formatting check; pybind11, numpy and pytest for the Python package
# and its tests; PyYAML, matplotlib and mypy for those tests, the examples and the type
# stubs; setuptools, pip and venv for `pip install --no-build-isolation .`).
# Idempotent: when everything is present it only checks, in well under a second.
set -euo pipefail

packages=(
  cmake make g++ pkg-config git
  libeigen3-dev libsundials-dev libbox2d-dev
  libosmesa6 libgl-dev libegl1-mesa-dev libpng-dev libfreetype-dev fonts-dejavu-core
  libcli11-dev libyaml-cpp-dev nlohmann-json3-dev libgmp-dev
  libgtest-dev libgmock-dev libbenchmark-dev libqhull-dev libglpk-dev
  libompl-dev ccache lld
  ffmpeg chromium clang libclang-rt-14-dev clang-format libmujoco-dev
  python3-distributed python3-dask python3-tqdm python3-pandas
  pybind11-dev python3-dev python3-numpy python3-pytest python3-yaml python3-matplotlib
  python3-setuptools python3-pip python3-venv mypy
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [ "$status" = installed ] || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install_deps: installing ${missing[*]}" >&2
as_root=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install_deps: need root (or sudo) to apt-get install ${missing[*]}" >&2; exit 1; }
  as_root=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
