# Bad input files exit 3 with file:line and the key path, and leave no output.
source "$(dirname "$0")/testlib.bash" "$@"

write_scenario "$TMP/good.yaml"

# check_bad NAME FILE EXPECTED-MESSAGE...: exit 3 from sim and check, every message, nothing written
check_bad() {
  local name=$1 file=$2
  shift 2
  expect_rc 3 "$BRISA" sim "$file" --out "$TMP/o/$name/run"
  for msg in "$@"; do expect_in "$ERR" "$msg"; done
  while read -r line; do
    case "$line" in "brisa: error: "*) ;; *) fail "$name: line without 'brisa: error: ': $line" ;; esac
  done <"$ERR"
  [ ! -e "$TMP/o" ] || fail "$name: output left behind: $(find "$TMP/o")"
  expect_rc 3 "$BRISA" check "$file"
  for msg in "$@"; do expect_in "$ERR" "$msg"; done
}

sed 's/^name: cli test$/name: cli test\ncolour: red/' "$TMP/good.yaml" >"$TMP/unknown.yaml"
check_bad unknown "$TMP/unknown.yaml" "unknown.yaml:3: colour = red: unknown key"

sed 's/^duration_s: 2$/duration_s: two/' "$TMP/good.yaml" >"$TMP/type.yaml"
check_bad type "$TMP/type.yaml" "type.yaml:4: duration_s = two: must be a number"

sed 's/^duration_s: 2$/duration_s: -5/' "$TMP/good.yaml" >"$TMP/negative.yaml"
check_bad negative "$TMP/negative.yaml" "negative.yaml:4: duration_s = -5: must be > 0"

sed 's/^boat: eboat$/boat: boats\/nope.yaml/' "$TMP/good.yaml" >"$TMP/noboat.yaml"
check_bad noboat "$TMP/noboat.yaml" "noboat.yaml:3: boat = boats/nope.yaml: file not found"

sed 's/^wind: {speed_kn: 12, from_deg: 270}$/wind: {speed_kn: 12, from_deg: 270/' "$TMP/good.yaml" >"$TMP/broken.yaml"
check_bad broken "$TMP/broken.yaml" "broken.yaml:" "invalid YAML"

# several problems: every one listed, one a line
sed -e 's/^duration_s: 2$/duration_s: -5/' -e 's/rudder_deg: 2,/rudder_deg: 75,/' \
  -e 's/^name: cli test$/name: cli test\nspeed: 3/' "$TMP/good.yaml" >"$TMP/many.yaml"
check_bad many "$TMP/many.yaml" "many.yaml:3: speed = 3: unknown key" \
  "many.yaml:5: duration_s = -5: must be > 0" "controller.commands[0].rudder_deg = 75: must be in [-60, 60]"
[ "$(wc -l <"$ERR")" -eq 3 ] || fail "many: expected 3 error lines, got: $(cat "$ERR")"

# a bad boat file is a bad input file too
sed 's/area_m2: [0-9.]*/area_m2: -1/' "$ROOT/data/boats/eboat.yaml" >"$TMP/badboat.yaml"
sed 's/^boat: eboat$/boat: badboat.yaml/' "$TMP/good.yaml" >"$TMP/usebad.yaml"
check_bad badboat "$TMP/usebad.yaml" "badboat.yaml:" "area_m2 = -1: must be > 0"

# a missing scenario file
check_bad missing "$TMP/does-not-exist.yaml" "does-not-exist.yaml: file not found"

# nothing staged next to the output directory either
leftover=$(find "$TMP" -name '.*brisa-tmp*')
[ -z "$leftover" ] || fail "temporary directories left: $leftover"
finish
