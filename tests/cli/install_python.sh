# `make install-python` (scripts/install-python.sh): the package and its data
# installed into a prefix import and run from elsewhere, without the repo's data.
source "$(dirname "$0")/testlib.bash" "$@"
PKG="$(dirname "$BRISA")/../python/brisa"
if [ ! -f "$PKG/__init__.py" ]; then
  echo "SKIP: the Python module is not built"
  exit 0
fi
expect_rc 0 bash "$ROOT/scripts/install-python.sh" "$PY" "$PKG" "$ROOT/data" "$TMP/site"
expect_in "$OUT" "import brisa OK"
[ -f "$TMP/site/brisa/data/tasks/Eboat63-v0.yaml" ] || fail "task files not installed"
run env -u BRISA_DATA_DIR PYTHONPATH="$TMP/site" "$PY" -c 'import brisa, os; print(os.environ["BRISA_DATA_DIR"])'
expect_in "$OUT" "$TMP/site/brisa/data"
finish
