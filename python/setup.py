"""The build step of `pip install ./python`: configures and builds the project's CMake targets of the
Python module (gaitsweep._core; gaitsweep._learn where LibTorch is found), then puts the package the build
assembled (build/python/gaitsweep: the modules and the .py files) into the wheel. Nothing downloads."""

import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

SOURCE = Path(__file__).resolve().parent.parent  # the repository: its CMakeLists.txt


class CMakeExtension(Extension):
    def __init__(self):
        super().__init__("gaitsweep._core", sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        reuse = os.environ.get("GAITSWEEP_BUILD_DIR")
        jobs = os.environ.get("GAITSWEEP_BUILD_JOBS", str(os.cpu_count() or 1))
        if reuse:  # a configured tree, built as it is configured (its own interpreter, its tests)
            build = Path(reuse).resolve()
            if not (build / "CMakeCache.txt").exists():
                sys.exit(f"GAITSWEEP_BUILD_DIR = {build} is not a configured build tree (no CMakeCache.txt)")
        else:
            build = Path(tempfile.mkdtemp(prefix="gaitsweep-pip-"))
            subprocess.run(["cmake", "-S", str(SOURCE), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                            f"-DPython_EXECUTABLE={sys.executable}"], check=True)
        targets = ["gaitsweep_core"]
        listed = subprocess.run(["cmake", "--build", str(build), "--target", "help"], capture_output=True,
                                text=True).stdout
        if "gaitsweep_learn_module" in listed:  # built only where LibTorch is found
            targets.append("gaitsweep_learn_module")
        subprocess.run(["cmake", "--build", str(build), "-j", jobs, "--target", *targets], check=True)
        built = build / "python" / "gaitsweep"
        into = Path(self.build_lib) / "gaitsweep"
        into.mkdir(parents=True, exist_ok=True)
        for f in built.iterdir():
            if f.suffix in (".so", ".py"):
                shutil.copy2(f, into / f.name)
        if not reuse:  # the temporary build tree, hundreds of megabytes, goes
            shutil.rmtree(build, ignore_errors=True)


setup(ext_modules=[CMakeExtension()], cmdclass={"build_ext": CMakeBuild})
