#!/usr/bin/env bash
# `cgcm info SCENE` refuses every scene `cgcm run` refuses before running, with the same
# message (exit 2, naming file and line), and reads a particle file to report its count.
# Usage: info_validation_test.sh CGCM WORKDIR
set -uo pipefail
cgcm=$1 work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fails=0
check() { if "${@:2}"; then echo "ok   $1"; else echo "FAIL $1"; fails=$((fails + 1)); fi; }
scene() {  # scene NAME CSV_ROWS [EXTRA_TOML]: a file scene in NAME/
  mkdir -p "$1"
  printf '%b' "$2" >"$1/particles.csv"
  printf '[domain]\nsize = [8, 8, 8]\n[material]\nd = 1e-4\nY_soft = 1e6\n[initial]\nkind = "file"\nfile = "particles.csv"\n%b[run]\nduration = 1e-5\n' "${3:-}" >"$1/scene.toml"
}
refused_alike() {  # refused_alike NAME EXPECTED_TEXT
  "$cgcm" info "$1/scene.toml" >"$1/info.out" 2>"$1/info.err"; local ri=$?
  "$cgcm" run "$1/scene.toml" --out "$1/run" --quiet >"$1/run.out" 2>"$1/run.err"; local rr=$?
  check "$1: info exits 2 ($ri)" test $ri -eq 2
  check "$1: run exits 2 ($rr)" test $rr -eq 2
  check "$1: same message" cmp -s "$1/info.err" "$1/run.err"
  check "$1: message: $2" grep -qF -- "$2" "$1/info.err"
  check "$1: run wrote nothing" test ! -e "$1/run"
}
good='4e-4,4e-4,4e-4,5e-5\n2e-4,2e-4,2e-4,5e-5,0.1,0,0\n'
scene nan "${good}1e-4,nan,1e-4,5e-5\n";   refused_alike nan "particles.csv:3: 'nan' is not a number"
scene short "${good}1e-4,1e-4,1e-4\n";     refused_alike short "particles.csv:3: expected 4 or 7 columns"
scene negative "${good}1e-4,1e-4,1e-4,-5e-5\n"; refused_alike negative "particles.csv:3: radius must be > 0"
scene outside "${good}1e-4,9e-4,1e-4,5e-5\n";   refused_alike outside "particles.csv:3: the centre y = 0.0009 m is outside the box"
scene empty "# nothing\n";                 refused_alike empty "particles.csv: the particle list is empty"
scene interval "$good" "";
sed -i 's/^duration = 1e-5$/duration = 1e-5\nsnapshot_interval = 0/' interval/scene.toml
refused_alike interval "scene.toml:11: [run] snapshot_interval = 0 is outside the allowed range"
scene pgf "$good" "[effects]\ngas = true\npressure_gradient_force = false\n[gas]\ncell_size = 2\n"
refused_alike pgf "pressure_gradient_force = false is not supported"

# accepted: the count read from the file, the largest overlap reported
scene fine "$good"
"$cgcm" info fine/scene.toml >fine/info.out 2>&1; rc=$?
check "fine: info exits 0" test $rc -eq 0
check "fine: count read from the file" grep -qE "particles +2  \(phi = .*read from .*fine/particles.csv" fine/info.out
"$cgcm" info fine/scene.toml --json >fine/info.json 2>&1
check "fine: json count" /usr/bin/python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); sys.exit(j["particles"]["count"] != 2 or j["particles"]["count_source"] != "file")' fine/info.json
scene heavy '4e-4,4e-4,4e-4,5e-5\n4.3e-4,4e-4,4e-4,5e-5\n'
"$cgcm" info heavy/scene.toml >heavy/info.out 2>&1
check "heavy: info warns with the launch speed" grep -qE "warning .*overlap by 70 % .* launch them apart at [0-9.]+ m/s.*relax = true" heavy/info.out

[ $fails -eq 0 ] && echo "all info-validation checks passed" || { echo "$fails checks failed; outputs in $work"; exit 1; }
