#!/usr/bin/env bash
# Quick start: install what is missing, build fingergait and its Python package, install the
# package for the system interpreter (under /usr/local, where `cmake --install` puts it:
# /usr/local/lib/python3.X/dist-packages is on Debian's python3 path), and run the main job —
# the 120° rotation of the ellipse (4 cos u, 2.5 sin u) by three 3R fingers of the paper's
# section 7.3 into out/ellipse_rotate_120 — and the force-closure atlas of Fig. 2 into out/fig2.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DFINGERGAIT_BUILD_TESTS=OFF \
      -DFINGERGAIT_BUILD_BENCH=OFF >/dev/null
cmake --build build --target fingergait fingergait_python -j"$(nproc)"

# The Python package (the component "python" alone; needs root for /usr/local).
as_root=()
[ "$(id -u)" -eq 0 ] || as_root=(sudo)
"${as_root[@]}" cmake --install build --component python >/dev/null
python=$(sed -n 's/^Python3_EXECUTABLE:[A-Z]*=//p' build/CMakeCache.txt)
(cd / && "$python" -c 'import fingergait as fg; print("quickstart: import fingergait works for",
                       __import__("sys").executable, "from", fg.__file__)')
# A python3 earlier on PATH (pyenv's, say) is another interpreter, with its own site
# directory and without Debian's numpy. When it has the same ABI as the one the module is
# built for, a .pth file in its site directory lets it see the package and Debian's numpy
# (appended to its path: its own packages still come first); else, a note.
on_path=$(command -v python3 || true)
if [[ -n $on_path ]] && ! (cd / && python3 -c 'import fingergait' 2>/dev/null); then
  soabi='import sysconfig; print(sysconfig.get_config_var("SOABI"))'
  if [[ $(python3 -c "$soabi") == $("$python" -c "$soabi") ]]; then
    dirs=$(cd / && "$python" -c 'import os, fingergait, numpy
print(os.path.dirname(os.path.dirname(fingergait.__file__)))
print(os.path.dirname(os.path.dirname(numpy.__file__)))')
    site=$(python3 -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
    printf '%s\n' "$dirs" > "$site/fingergait-system.pth"
    if (cd / && python3 -c 'import fingergait'); then
      echo "quickstart: python3 on PATH ($on_path) sees the package too, through" \
           "$site/fingergait-system.pth" >&2
    else
      echo "quickstart: note: python3 on PATH ($on_path) still does not import the package;" \
           "use $python" >&2
    fi
  else
    echo "quickstart: note: python3 on PATH is $on_path, another interpreter than $python," \
         "and does not see the package; use $python (or build for it:" \
         "cmake -DPython3_EXECUTABLE=...)" >&2
  fi
fi

build/cli/fingergait run scenarios/ellipse_rotate_120.yaml --out out/ellipse_rotate_120
build/cli/fingergait atlas --object ellipse:4,2.5 --mu 0.3 --fingers 2 --res 512 --out out/fig2
