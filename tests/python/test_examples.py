"""examples/python run headless (MPLBACKEND=Agg) and write their figures."""

import os
import subprocess
import sys

import pathlib

import pytest

import fingergait as fg
from conftest import SOURCE_DIR

# The examples import the package under test, wherever it was imported from.
PACKAGE_PARENT = str(pathlib.Path(fg.__file__).resolve().parents[1])


@pytest.mark.parametrize("script,args", [
    ("fig2_atlas.py", ["--res", "64"]),
    ("run_example.py", []),
])
def test_example_writes_its_figure(tmp_path, script, args):
    out = tmp_path / "figure.png"
    r = subprocess.run([sys.executable, SOURCE_DIR / "examples" / "python" / script, *args,
                        "--out", out], capture_output=True, text=True, cwd=tmp_path,
                       env={**os.environ, "MPLBACKEND": "Agg", "PYTHONPATH": PACKAGE_PARENT},
                       check=False)
    assert r.returncode == 0, r.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert r.stdout.startswith(f"wrote {out}")
