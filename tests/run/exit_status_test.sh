#!/usr/bin/env bash
# `cgcm run` names each way a run ends, with its exit status and summary.json "status":
#   0 finished, 2 bad input (nothing written), 3 diverged, 4 failed, 130 interrupted.
# A failed write (a file-size limit, a snapshot path that cannot be written) leaves every
# earlier snapshot readable and the last checkpoint resumable, and the resumed run ends
# exactly where an uninterrupted one does.
# Usage: exit_status_test.sh CGCM CGCM_ANALYZE SCENE WORKDIR
set -uo pipefail
cgcm=$1 analyze=$2 scene=$3 work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fails=0
check() {  # check DESCRIPTION COMMAND...
  if "${@:2}"; then echo "ok   $1"; else echo "FAIL $1"; fails=$((fails + 1)); fi
}
status_of() { /usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["status"])' "$1/summary.json"; }
field() { /usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); exec("print(d" + sys.argv[2] + ")")' "$1/summary.json" "$2"; }
run() { "$cgcm" run "$scene" --quiet --set run.duration=1e-3 --set run.snapshot_interval=2.5e-4 "$@"; }
readable() { for f in "$1"/hdf5/snapshot_*.h5; do "$analyze" "$f" --out "$work/an" --no-vti >/dev/null 2>&1 || return 1; done; }

# finished: 0
run --out fin >fin.out 2>&1; rc=$?
check "finished: exit 0" test $rc -eq 0
check "finished: status" test "$(status_of fin)" = finished
snaps=$(ls fin/hdf5 | wc -l)
check "finished: 4 snapshots" test "$snaps" -eq 4

# bad input: 2, nothing written
"$cgcm" run "$scene" --quiet --out bad --set run.snapshot_interval=0 >bad.out 2>&1; rc=$?
check "bad input: exit 2" test $rc -eq 2
check "bad input: names the key" grep -q "snapshot_interval" bad.out
check "bad input: nothing written" test ! -e bad

# failed, file-size limit: in a 22^3 d box the first snapshot (0.81 MB) fits under 1000 KiB,
# its checkpoint (1.3 MB) does not: exit 4, the snapshot stays readable
(ulimit -f 1000; run --out lim --set 'domain.size=[22, 22, 22]' >lim.out 2>&1); rc=$?
check "file-size limit: exit 4 (no crash: $rc)" test $rc -eq 4
check "file-size limit: status failed" test "$(status_of lim)" = failed
check "file-size limit: error names the file" grep -q "checkpoint.h5.*File too large" lim/summary.json
check "file-size limit: earlier snapshot readable" readable lim
check "file-size limit: no temporary left" test -z "$(find lim -name '*.tmp')"

# failed on a resumed run: the third snapshot's path is taken by a directory
run --out blk --max-steps 700 >/dev/null 2>&1  # two snapshots and a checkpoint at step 700
third=$(ls fin/hdf5 | sed -n 3p)
mkdir -p "blk/hdf5/$third.tmp" && touch "blk/hdf5/$third.tmp/x"
run --out blk --resume >blk.out 2>&1; rc=$?
check "blocked snapshot: exit 4" test $rc -eq 4
check "blocked snapshot: status failed" test "$(status_of blk)" = failed
check "blocked snapshot: names the last checkpoint" test "$(field blk '["checkpoint"]["step"]')" = 700
check "blocked snapshot: earlier snapshots readable" readable blk
rm -rf "blk/hdf5/$third.tmp"
run --out blk --resume >blk2.out 2>&1; rc=$?
check "resumed after the failure: exit 0" test $rc -eq 0
check "resumed after the failure: ends where the uninterrupted run ends" \
  test "$(field blk '["budget_final"]')" = "$(field fin '["budget_final"]')"

# diverged: two spheres overlapping by 70 % of d at an explicit dt 100 times the limit
mkdir -p div
printf '4e-4,4e-4,4e-4,5e-5\n4.3e-4,4e-4,4e-4,5e-5\n' >div/pair.csv
cat >div/scene.toml <<'EOF'
[domain]
size = [8, 8, 8]
[material]
d = 1e-4
Y_soft = 1e6
[initial]
kind = "file"
file = "pair.csv"
[time_step]
rule = "explicit"
dt = 1e-5
allow_dt_above_limit = true
[run]
duration = 1e-3
EOF
"$cgcm" run div/scene.toml --out div/run --quiet >div.out 2>&1; rc=$?
check "diverged: exit 3" test $rc -eq 3
check "diverged: status" test "$(status_of div/run)" = diverged
check "diverged: names particle, step and quantity" grep -q "particle id .* exploded: speed .* (step " div/run/summary.json
check "diverged: the overlap was warned about" grep -q "warning: .*pair.csv: particles 0 and 1 overlap by 70 %" div.out

# interrupted: 130, checkpoint written
timeout --preserve-status -s INT 2 "$cgcm" run "$scene" --out int --quiet --set run.duration=10 >int.out 2>&1; rc=$?
check "interrupted: exit 130" test $rc -eq 130
check "interrupted: status" test "$(status_of int)" = interrupted
check "interrupted: checkpoint" test -f int/checkpoint.h5

if [ $fails -ne 0 ]; then
  echo "$fails checks failed; outputs in $work"
  exit 1
fi
echo "all exit-status checks passed"
