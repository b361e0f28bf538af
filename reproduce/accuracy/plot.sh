#!/usr/bin/env bash
# Plots the CSV tables of cgcm-accuracy-cost (reproduce/accuracy/run.sh) into PNGs.
#   reproduce/accuracy/plot.sh DIR
set -euo pipefail
dir=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# strip the '#' comments and the header line: gnuplot reads plain comma-separated rows
for f in "$dir"/*.csv; do
  grep -v '^#' "$f" | tail -n +2 > "$tmp/$(basename "$f" .csv).dat"
done
# one series (A, model) per contiguous block, ordered by Y, so that gnuplot joins its points
for t in softening_capture softening_clusters; do
  if [ -f "$tmp/$t.dat" ]; then
    sort -t, -k1,1g -k4,4g -k3,3g "$tmp/$t.dat" > "$tmp/$t.sorted" && mv "$tmp/$t.sorted" "$tmp/$t.dat"
  fi
done
cd "$tmp"

gnuplot <<GP
set terminal pngcairo size 1200,500 font ",10"
set datafile separator ","
set datafile missing "nan"
set output "$dir/timestep.png"
set multiplot layout 1,2 title "Sweep 1: dt = t_c/k (Y = 1e6 Pa, d = 75 um)"
set logscale xy
set xlabel "k = t_c / dt"
set ylabel "relative error"
set format y "10^{%L}"
set key bottom left
plot "timestep_collision.dat" using 1:(\$2==0.2 ? \$7 : 1/0) w lp pt 7 t "|e/e_p - 1|, e_p = 0.5 (mean over phases)", \
     "" using 1:(\$2==0.2 ? \$5 : 1/0) w lp pt 5 t "|e/e_p - 1|, e_p = 0.9", \
     "" using 1:(\$2==0.2 ? abs(\$9) : 1/0) w lp pt 9 t "|contact time / t_c - 1|", \
     "timestep_gas.dat" using 1:4 w lp pt 11 t "elastic gas: max |E - E_0|/E_0"
unset format y
set ylabel "wall time per tau_p^St [s] (N = gas size)"
unset logscale y
set logscale y
set y2label "cooling rate / Haff"
set y2range [0.8:1.05]
set y2tics
set ytics nomirror
set key top left
plot "timestep_gas.dat" using 1:11 w lp pt 7 axes x1y1 t "wall per tau_p^St", \
     "" using 1:6:7 w yerrorlines pt 5 axes x1y2 t "cooling rate / Haff (right)"
unset multiplot

set output "$dir/softening_gas.png"
unset y2tics; unset y2label; unset y2range
set ytics mirror
set multiplot layout 1,2 title "Sweep 2a: softening, cooling granular gas (phi = 0.1, e_p = 0.9)"
set logscale x
unset logscale y
set xlabel "Young's modulus Y [Pa]"
set ylabel "ratio"
set key bottom right
plot "softening_gas.dat" using 1:5:6 w yerrorlines pt 7 t "cooling rate / Haff", \
     "" using 1:(\$7/\$8) w lp pt 5 t "Z / Z_{kinetic theory}"
set logscale y
set ylabel "wall time per tau_p^St [s]"
set key top left
plot "softening_gas.dat" using 1:(\$2==1 ? \$11 : 1/0) w lp pt 7 t "measured", \
     "" using 1:(\$2==0 ? \$11 : 1/0) w p pt 6 ps 2 t "extrapolated ~ Y^{2/5}", \
     "" using 1:9 w l dt 2 axes x1y1 t "contacts per particle (same axis)"
unset multiplot

set terminal pngcairo size 1200,500 font ",10"
set output "$dir/softening_capture.png"
set multiplot layout 1,2 title "Sweep 2b: cohesive head-on impacts, e_p = 0.9, d = 75 um"
set logscale xy
set xlabel "Young's modulus Y (plain) or Y^S (modified) [Pa]"
set ylabel "capture speed / capture speed (real, Y^R = 7e10 Pa)"
set key top right
plot "softening_capture.dat" using 3:(\$1==1e-19 && \$4==0 ? \$9 : 1/0) w lp pt 7 lc 1 t "plain (2.8), Bo* = 96", \
     "" using 3:(\$1==1e-18 && \$4==0 ? \$9 : 1/0) w lp pt 7 lc 2 t "plain, Bo* = 960", \
     "" using 3:(\$1==4e-18 && \$4==0 ? \$9 : 1/0) w lp pt 7 lc 3 t "plain, Bo* = 3840", \
     "" using 3:(\$1==1e-19 && \$4==1 ? \$9 : 1/0) w lp pt 4 lc 1 dt 2 t "modified (2.10), Bo* = 96", \
     "" using 3:(\$1==1e-18 && \$4==1 ? \$9 : 1/0) w lp pt 4 lc 2 dt 2 t "modified, Bo* = 960", \
     "" using 3:(\$1==4e-18 && \$4==1 ? \$9 : 1/0) w lp pt 4 lc 3 dt 2 t "modified, Bo* = 3840"
unset logscale y
set xlabel "impact speed / capture speed (real)"
set ylabel "e_{coh}"
set key bottom right
set yrange [0:1]
plot "softening_restitution.dat" using 5:(\$1==1e-19 && \$3==7e10 && \$4==0 ? \$8 : 1/0) w lp pt 7 lc rgb "black" lw 2 t "real (plain, Y^R), Bo* = 96", \
     "" using 5:(\$1==1e-19 && \$3==1e6 && \$4==0 ? \$7 : 1/0) w lp pt 5 lc 1 t "plain, Y = 1e6", \
     "" using 5:(\$1==1e-19 && \$3==1e8 && \$4==0 ? \$7 : 1/0) w lp pt 5 lc 2 t "plain, Y = 1e8", \
     "" using 5:(\$1==1e-19 && \$3==1e5 && \$4==1 ? \$7 : 1/0) w lp pt 4 lc 3 dt 2 t "modified, Y^S = 1e5", \
     "" using 5:(\$1==1e-19 && \$3==1e6 && \$4==1 ? \$7 : 1/0) w lp pt 4 lc 1 dt 2 t "modified, Y^S = 1e6", \
     "" using 5:(\$1==1e-19 && \$3==1e8 && \$4==1 ? \$7 : 1/0) w lp pt 4 lc 2 dt 2 t "modified, Y^S = 1e8"
unset multiplot
set yrange [*:*]

set output "$dir/skin.png"
set multiplot layout 1,2 title "Sweep 3: Verlet skin (phi = 0.3, elastic gas, Y = 1e6 Pa); missed contacts vs brute force: see skin.csv"
unset logscale x
set logscale y
set xlabel "skin / d"
set ylabel "steps"
set key top left
plot "skin.dat" using 1:8 w lp pt 7 t "steps per rebuild (engine rule)", \
     "" using 1:9 w lp pt 5 t "steps until a frozen list misses (min)", \
     "" using 1:(\$5+0.5) w lp pt 9 t "missed contacts + 0.5"
unset logscale y
set ylabel "wall time / wall time at skin 0.3 d"
set key top right
plot "skin.dat" using 1:13 w lp pt 7 t "wall time ratio"
unset multiplot
GP

if [ -s softening_clusters.dat ]; then
gnuplot <<GP
set terminal pngcairo size 1200,500 font ",10"
set datafile separator ","
set output "$dir/softening_clusters.png"
set multiplot layout 1,2 title "Sweep 2c: cohesive cooling gas (512 spheres, phi = 0.1, mu_p = 0.5), after 10 mean free times"
set logscale xy
set xlabel "Young's modulus Y (plain) or Y^S (modified) [Pa]"
set ylabel "coordination number"
set key top right
plot "softening_clusters.dat" using 3:(\$1==1e-18 && \$4==0 ? \$5 : 1/0) w lp pt 7 lc 1 t "plain, Bo* = 960", \
     "" using 3:(\$1==1e-18 && \$4==1 ? \$5 : 1/0) w lp pt 4 lc 1 dt 2 t "modified, Bo* = 960", \
     "" using 3:(\$1==4e-18 && \$4==0 ? \$5 : 1/0) w lp pt 7 lc 2 t "plain, Bo* = 3840", \
     "" using 3:(\$1==4e-18 && \$4==1 ? \$5 : 1/0) w lp pt 4 lc 2 dt 2 t "modified, Bo* = 3840"
set ylabel "number-mean cluster size"
plot "softening_clusters.dat" using 3:(\$1==1e-18 && \$4==0 ? \$6 : 1/0) w lp pt 7 lc 1 t "plain, Bo* = 960", \
     "" using 3:(\$1==1e-18 && \$4==1 ? \$6 : 1/0) w lp pt 4 lc 1 dt 2 t "modified, Bo* = 960", \
     "" using 3:(\$1==4e-18 && \$4==0 ? \$6 : 1/0) w lp pt 7 lc 2 t "plain, Bo* = 3840", \
     "" using 3:(\$1==4e-18 && \$4==1 ? \$6 : 1/0) w lp pt 4 lc 2 dt 2 t "modified, Bo* = 3840"
unset multiplot
GP
fi
echo "plots: $dir/timestep.png softening_gas.png softening_capture.png softening_clusters.png skin.png"
