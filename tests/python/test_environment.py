"""The environment tier in Python: no OpenGL context raises fingergait.errors.EnvironmentFailure
(an OSError; the CLI's exit 5), not RuntimeError "internal error". In a child interpreter,
since a process opens its GL libraries once."""

import os
import subprocess
import sys

from conftest import EXAMPLE

CHILD = """
import sys
import fingergait as fg
from fingergait.errors import EnvironmentFailure
run = fg.run(sys.argv[1])
try:
    run.write(sys.argv[2], frames=True, size=(64, 48))
except EnvironmentFailure as e:
    assert isinstance(e, OSError)
    print("EnvironmentFailure:", e)
    sys.exit(0)
sys.exit("no EnvironmentFailure")
"""


def test_no_gl_context_raises_environment_failure(tmp_path):
    env = dict(os.environ)
    env["FINGERGAIT_OSMESA_LIBRARY"] = "libfingergait-no-such-osmesa.so"
    env["__EGL_VENDOR_LIBRARY_FILENAMES"] = str(tmp_path / "no-such-egl-vendor.json")
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, "-c", CHILD, str(EXAMPLE), str(out)], env=env,
                       capture_output=True, text=True, check=False)
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.startswith("EnvironmentFailure: GlContext: no backend: OSMesa: "), r.stdout
    assert not out.exists()
