#!/usr/bin/env bash
# The tools `make reproduce` renders with work on this machine, so that a fresh machine
# fails here, in `make test`, not with a "rendering failed" line deep in a 25-minute
# reproduce: gnuplot's pngcairo terminal (every PNG plot) and VTK's offscreen rendering
# under xvfb-run (figures/render_snapshot.py: the snapshot pictures, Figs. 4 and 11).
# Usage: tools_test.sh CGCM SCENE SOURCE_DIR WORKDIR
set -uo pipefail
cgcm=$1 scene=$2 src=$3 work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fails=0
check() { if "${@:2}"; then echo "ok   $1"; else echo "FAIL $1"; fails=$((fails + 1)); fi; }
png() { [ -s "$1" ] && [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]; }

printf 'set terminal pngcairo size 300,200 noenhanced\nset output "plot.png"\nplot sin(x)\n' | gnuplot 2>gnuplot.err
check "gnuplot pngcairo writes a PNG" png plot.png
"$cgcm" run "$scene" --out run --quiet --set run.duration=2.5e-4 --set run.snapshot_interval=2.5e-4 >run.out 2>&1
check "a run to render" test -f run/particles.pvd
xvfb-run -a /usr/bin/python3 "$src/figures/render_snapshot.py" run snapshot.png --size 300 300 >render.out 2>&1
check "render_snapshot.py under xvfb-run writes a PNG" png snapshot.png
[ $fails -eq 0 ] || { cat gnuplot.err render.out; echo "$fails checks failed; outputs in $work"; exit 1; }
