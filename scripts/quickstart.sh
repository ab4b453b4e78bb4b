#!/usr/bin/env bash
# Quick start: install what is missing, build fingergait, and run the main job — the
# force-closure atlas of the paper's Fig. 2 (two fingers on the ellipse (4 cos u, 2.5 sin u),
# μ = 0.3) into out/fig2.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DFINGERGAIT_BUILD_TESTS=OFF \
      -DFINGERGAIT_BUILD_BENCH=OFF >/dev/null
cmake --build build --target fingergait -j"$(nproc)"
build/cli/fingergait atlas --object ellipse:4,2.5 --mu 0.3 --fingers 2 --res 512 --out out/fig2
