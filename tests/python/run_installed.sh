#!/usr/bin/env bash
# The Python tests against the installed package (CTest python_api): the wheel of the build
# (build/<preset>/dist, target ecosim_wheel) is installed with pip, without an index, into a
# virtual environment of Debian's /usr/bin/python3 that sees the system's packages (numpy, pytest,
# torch), and pytest runs with that environment's python, from outside the source tree.
#   tests/python/run_installed.sh BUILD_DIR [pytest arguments]
# The environment (BUILD_DIR/python-venv) is made once and reused; a broken one is made again.
set -euo pipefail
if [ $# -lt 1 ]; then
  echo "usage: run_installed.sh BUILD_DIR [pytest arguments]" >&2
  exit 2
fi
build=$(cd "$1" && pwd)
shift
tests=$(cd "$(dirname "$0")" && pwd)
venv=$build/python-venv
unset PYTHONPATH  # the installed package, not a folder on the path

shopt -s nullglob
wheels=("$build"/dist/ecosim-*.whl)
if [ ${#wheels[@]} -ne 1 ]; then
  echo "run_installed.sh: expected one wheel in $build/dist, found ${#wheels[@]}:" \
       "build the target ecosim_wheel (cmake --build $build; it needs Debian's python3-pip," \
       "python3-setuptools and python3-wheel, which tools/setup.sh installs)" >&2
  exit 1
fi

if ! "$venv/bin/python" -m pip --version >/dev/null 2>&1; then
  rm -rf "$venv"
  if ! /usr/bin/python3 -m venv --system-site-packages "$venv"; then
    rm -rf "$venv"
    echo "run_installed.sh: /usr/bin/python3 -m venv failed; install Debian's python3-venv and" \
         "python3-pip (tools/setup.sh does)" >&2
    exit 1
  fi
fi
"$venv/bin/python" -m pip install --quiet --no-index --no-deps --force-reinstall \
  --disable-pip-version-check "${wheels[0]}"

cd "$venv"  # not the source tree: its python/ecosim must not shadow the installed package
"$venv/bin/python" - <<'PY'
import sys
import ecosim
if not ecosim.__file__.startswith(sys.prefix):
    sys.exit(f"run_installed.sh: ecosim imported from {ecosim.__file__}, not from {sys.prefix}")
print(f"ecosim {ecosim.__version__} installed in {sys.prefix}")
PY
exec "$venv/bin/python" -m pytest -q -p no:cacheprovider "$tests" "$@"
