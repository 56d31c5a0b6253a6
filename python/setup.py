"""Packs the Bazel-built extension into the vamrmp wheel.

setuptools does not compile anything here: the extension is
bazel-bin/python/vamrmp/_vamrmp.so (`bazel build //python:vamrmp/_vamrmp.so`),
or the file named by the environment variable VAMRMP_EXTENSION. The wheel is
platform-specific (cp311, linux_x86_64) and links the Debian libraries of
tools/setup.sh dynamically.
"""

import os
import shutil

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.dist import Distribution

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_EXTENSION = os.path.join(HERE, "..", "bazel-bin", "python", "vamrmp", "_vamrmp.so")


def extension_path():
    path = os.environ.get("VAMRMP_EXTENSION", DEFAULT_EXTENSION)
    if not os.path.isfile(path):
        raise SystemExit(
            f"vamrmp: the compiled extension {path} does not exist. Build it first with\n"
            "  bazel build //python:vamrmp/_vamrmp.so\n"
            "from the VA-MRMP checkout, or point VAMRMP_EXTENSION at it.")
    return path


class BuildPyWithExtension(build_py):
    """build_py that also copies the compiled extension into the package."""

    def run(self):
        super().run()
        target = os.path.join(self.build_lib, "vamrmp", "_vamrmp.so")
        shutil.copyfile(extension_path(), target)
        os.chmod(target, 0o755)


class BinaryDistribution(Distribution):
    """Marks the wheel as platform-specific: it holds a compiled module."""

    def has_ext_modules(self):
        return True


setup(cmdclass={"build_py": BuildPyWithExtension}, distclass=BinaryDistribution)
