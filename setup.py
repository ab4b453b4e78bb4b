"""Builds the extension module fingergait._fingergait through the project's CMake build (see
pyproject.toml): configured for the interpreter that runs pip (Python3_EXECUTABLE), tests
and benchmarks off, only the target fingergait_python built, in build-pip/ beside the
sources. Everything else about the package is in pyproject.toml."""

import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


class CMakeExtension(Extension):
    """The extension module, built by CMake rather than by setuptools' compiler."""

    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = ROOT / "build-pip" / f"py{sys.version_info[0]}{sys.version_info[1]}"
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build_dir),
                        "-DCMAKE_BUILD_TYPE=Release", "-DFINGERGAIT_BUILD_TESTS=OFF",
                        "-DFINGERGAIT_BUILD_BENCH=OFF", "-DFINGERGAIT_BUILD_PYTHON=ON",
                        f"-DPython3_EXECUTABLE={sys.executable}"], check=True)
        subprocess.run(["cmake", "--build", str(build_dir), "--target", "fingergait_python",
                        "-j", jobs], check=True)
        built = sorted((build_dir / "python" / "fingergait").glob("_fingergait*.so"))
        if len(built) != 1:
            raise RuntimeError(f"expected one _fingergait*.so in {build_dir}, found {built}")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], target)


setup(
    ext_modules=[CMakeExtension("fingergait._fingergait")],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": str(ROOT / "build-pip" / "setuptools")}},
)
