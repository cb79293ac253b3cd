"""setuptools' part beyond pyproject.toml: the wheel holds a compiled module (_ecosim, built by
CMake), so it is CPython's and this platform's (cp311-cp311-linux_x86_64), not a pure-Python
wheel; and a folder without that module (python/ of the source tree) is refused by name."""
import glob
import os
import sys

from setuptools import setup
from setuptools.dist import Distribution


class CompiledCore(Distribution):
    def has_ext_modules(self):
        return True


if not glob.glob(os.path.join(os.path.dirname(os.path.abspath(__file__)), "ecosim", "_ecosim*.so")):
    sys.exit("ecosim: no compiled core ecosim/_ecosim*.so here; build it with CMake and install the "
             "wheel it makes: pip install build/release/dist/ecosim-*.whl (docs/python.md)")

setup(distclass=CompiledCore)
