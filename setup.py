"""Builds the Python module homotopath with CMake (python/CMakeLists.txt) for the
interpreter that runs pip: `pip install --no-build-isolation .` (docs/python.md).

The CMake build lives in build-pip/ (HOMOTOPATH_PIP_BUILD_DIR to change it) and builds
only the module's target; CMAKE_BUILD_PARALLEL_LEVEL sets the jobs (default 2)."""

import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent
BUILD_BASE = pathlib.Path(os.environ.get("HOMOTOPATH_PIP_BUILD_DIR", ROOT / "build-pip"))


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = BUILD_BASE / "cmake"
        configure = [
            "cmake", "-S", str(ROOT), "-B", str(build_dir),
            "-DCMAKE_BUILD_TYPE=Release",
            f"-DPython3_EXECUTABLE={sys.executable}",
            "-DHOMOTOPATH_BUILD_PYTHON=ON",
            "-DHOMOTOPATH_BUILD_TESTS=OFF",
            "-DHOMOTOPATH_BUILD_CLI=OFF",
            "-DHOMOTOPATH_BUILD_BENCH=OFF",
            "-DHOMOTOPATH_BUILD_EXAMPLES=OFF",
            "-DHOMOTOPATH_BUILD_EMBEDDED_TESTS=OFF",
        ]
        subprocess.check_call(configure)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", "2")
        subprocess.check_call(["cmake", "--build", str(build_dir), "--target", "homotopath_python", "-j", jobs])
        built = sorted((build_dir / "python" / "homotopath").glob("_core*.so"))
        if not built:
            raise RuntimeError(f"no _core module in {build_dir / 'python' / 'homotopath'}")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(built[-1], target)


BUILD_BASE.mkdir(parents=True, exist_ok=True)
setup(
    packages=["homotopath"],
    package_dir={"homotopath": "python/homotopath"},
    package_data={"homotopath": ["py.typed", "__init__.pyi"]},
    ext_modules=[CMakeExtension("homotopath._core")],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": str(BUILD_BASE)}, "egg_info": {"egg_base": str(BUILD_BASE)}},
    zip_safe=False,
)
