#!/usr/bin/env bash
# Installs the built Python package `brisa` and the shipped data (boats,
# tasks, scenarios) for one interpreter, without pip:
#   scripts/install-python.sh PYTHON PACKAGE_DIR DATA_DIR [PREFIX]
# PREFIX defaults to the interpreter's first site-packages directory
# (uses sudo when that is not writable).
set -euo pipefail
py=$1 pkg=$2 data=$3 prefix=${4:-}
[ -f "$pkg/__init__.py" ] || { echo "install-python: $pkg is not a built package (run make build)" >&2; exit 1; }
if [ -z "$prefix" ]; then
  prefix=$("$py" -c 'import site; print(site.getsitepackages()[0])')
fi
sudo_cmd=()
mkdir -p "$prefix" 2>/dev/null || true
if [ ! -w "$prefix" ] && [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
"${sudo_cmd[@]}" rm -rf "$prefix/brisa"
"${sudo_cmd[@]}" mkdir -p "$prefix/brisa/data"
"${sudo_cmd[@]}" cp "$pkg"/*.py "$pkg"/_brisa*.so "$prefix/brisa/"
"${sudo_cmd[@]}" cp -r "$data/boats" "$data/tasks" "$data/scenarios" "$prefix/brisa/data/"
echo "install-python: brisa installed in $prefix/brisa (data in $prefix/brisa/data)"
(cd / && env -u BRISA_DATA_DIR PYTHONPATH="$prefix" "$py" -c 'import brisa; e = brisa.make("Eboat63-v0"); e.reset(seed=0); print("install-python: import brisa OK,", brisa.task_ids())')
