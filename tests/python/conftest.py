"""Fixtures of the Python package's tests: the source tree, the built `fingergait` program
(FINGERGAIT_EXE, which ctest sets) to compare with, and the runs the tests share."""

import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get(
    "FINGERGAIT_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
EXAMPLE = SOURCE_DIR / "scenarios" / "ellipse_rotate_120.yaml"
DISK_TASK = SOURCE_DIR / "scenarios" / "tasks" / "disk_three_fingers_90.yaml"


@pytest.fixture(scope="session")
def cli():
    """Runs the fingergait program: cli(*args, input=None) -> CompletedProcess (text)."""
    exe = os.environ.get("FINGERGAIT_EXE")
    if not exe or not os.access(exe, os.X_OK):
        pytest.fail("FINGERGAIT_EXE must name the built fingergait program (ctest sets it)")

    def call(*args, input=None):
        return subprocess.run([exe, *map(str, args)], input=input, capture_output=True,
                              text=True, cwd=SOURCE_DIR, check=False)
    return call


@pytest.fixture(scope="session")
def example_run():
    """fg.run of the 120° ellipse rotation, once for the session."""
    import fingergait as fg
    return fg.run(EXAMPLE)


@pytest.fixture(scope="session")
def example_cli_dir(cli, tmp_path_factory):
    """`fingergait run` of the example with small frames, once for the session."""
    out = tmp_path_factory.mktemp("cli") / "run"
    r = cli("run", EXAMPLE, "--out", out, "--size", "160x120")
    assert r.returncode == 0, r.stderr
    return out
