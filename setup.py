"""The Python module for pip and `python3 -m build`: the sources CMake builds (python/*.cpp)
against the headers in include/ and Debian's Eigen, with the checked-in type stubs beside it."""
import pathlib
import re
import shutil
import subprocess

from pybind11.setup_helpers import Pybind11Extension, ParallelCompile, build_ext
from setuptools import setup

ROOT = pathlib.Path(__file__).parent


def version():
    text = (ROOT / "include/unicycle_control/version.hpp").read_text()
    parts = [re.search(rf"#define UNICYCLE_CONTROL_VERSION_{p} (\d+)", text).group(1)
             for p in ("MAJOR", "MINOR", "PATCH")]
    return ".".join(parts)


def eigen_include():
    try:
        flags = subprocess.run(["pkg-config", "--cflags-only-I", "eigen3"], check=True,
                               capture_output=True, text=True).stdout.split()
        return [f[2:] for f in flags if f.startswith("-I")]
    except (OSError, subprocess.CalledProcessError):
        return ["/usr/include/eigen3"]  # Debian's libeigen3-dev


class BuildWithStubs(build_ext):
    """build_ext, then the stubs (python/unicycle_control.pyi): beside the module, where editors
    look, and as the stub-only package unicycle_control-stubs (PEP 561), where mypy looks (it
    takes no stubs of a single module from site-packages)."""

    def run(self):
        super().run()
        stubs = ROOT / "python/unicycle_control.pyi"
        lib = pathlib.Path(self.build_lib)
        shutil.copy(stubs, lib)
        (lib / "unicycle_control-stubs").mkdir(exist_ok=True)
        shutil.copy(stubs, lib / "unicycle_control-stubs/__init__.pyi")


ParallelCompile("NPY_NUM_BUILD_JOBS").install()
setup(
    version=version(),
    ext_modules=[Pybind11Extension(
        "unicycle_control",
        sorted(str(p.relative_to(ROOT)) for p in (ROOT / "python").glob("*.cpp")),
        include_dirs=["include", *eigen_include()],
        cxx_std=17)],
    cmdclass={"build_ext": BuildWithStubs},
    packages=[],  # one extension module, no Python package
    zip_safe=False,
)
