# Helpers for the tests/cli/*.sh end-to-end tests (sourced; not a test itself).
# Each test is run by ctest as: bash TEST.sh path/to/brisa repo-root
BRISA="${1:?usage: $0 path/to/brisa repo-root}"
ROOT="${2:?usage: $0 path/to/brisa repo-root}"
case "$BRISA" in /*) ;; *) BRISA="$PWD/$BRISA" ;; esac
PY=/usr/bin/python3
export BRISA_DATA_DIR="$ROOT/data"
TMP="$(mktemp -d)"
OUT="$TMP/.stdout" ERR="$TMP/.stderr"  # of the last run
trap 'rm -rf "$TMP"' EXIT
FAILS=0

fail() { echo "FAIL: $*"; FAILS=$((FAILS + 1)); }

# run CMD...: runs it, keeps exit code in RC, stdout in $TMP/out, stderr in $TMP/err
run() {
  "$@" >"$OUT" 2>"$ERR"
  RC=$?
}

# expect_rc WANT CMD...
expect_rc() {
  local want=$1
  shift
  run "$@"
  [ "$RC" -eq "$want" ] || fail "exit $RC, expected $want: $* (stderr: $(head -c 400 "$ERR"))"
}

# expect_in FILE TEXT: FILE contains TEXT (fixed string)
expect_in() {
  grep -qF -- "$2" "$1" || fail "'$2' not in $(basename "$1"): $(head -c 400 "$1")"
}

# A small valid scenario (2 s, waves) written to $1.
write_scenario() {
  cat >"$1" <<'YAML'
version: 1
name: cli test
boat: eboat
duration_s: 2
seed: 0
start: {heading_deg: 0, surge_mps: 1}
wind: {speed_kn: 12, from_deg: 270}
waves: {model: gerstner, significant_height_m: 0.3, peak_period_s: 3, from_deg: 250}
waypoints: {tolerance_m: 5, points: [[2, 0]]}
controller:
  commands:
    - {t_s: 0, rudder_deg: 2, sheet_deg: 45, propeller: 0}
    - {t_s: 1, rudder_deg: 0}
events:
  - {t_s: 1.5, wind: {from_deg: 280}}
output: {log_period_s: 0.1}
YAML
}

finish() {
  if [ "$FAILS" -gt 0 ]; then
    echo "$FAILS check(s) failed"
    exit 1
  fi
  echo "all checks passed"
}
