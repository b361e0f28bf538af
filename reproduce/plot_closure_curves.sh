#!/usr/bin/env bash
# PNG plots of the CSVs written by cgcm-closure-curves (one per figure panel).
set -euo pipefail
dir=$1
plot() {  # plot CSV YLABEL LOGY(0/1) COLUMNS...
  local csv=$1 ylabel=$2 logy=$3; shift 3
  local png=${csv%.csv}.png cmds="" i=0
  for c in "$@"; do
    [ $i -gt 0 ] && cmds+=", "
    cmds+="'$csv' using 1:$c with lines lw 2 title columnheader($c)"
    i=$((i + 1))
  done
  gnuplot <<GP
set datafile separator ','
set terminal pngcairo size 800,600 noenhanced
set output '$png'
set key top left
set grid
set title "$(sed -n '1s/^# //p' "$csv" | cut -c1-100)"
set xlabel "$(head -2 "$csv" | tail -1 | cut -d, -f1)"
set ylabel "$ylabel"
$( [ "$logy" = 1 ] && echo 'set logscale y' )
plot $cmds
GP
}
plot "$dir/fig03b_pressure.csv" "p / (rho_s T)" 1 2 3
plot "$dir/fig05b_bulk_viscosity.csv" "mu_b / (rho_s d sqrt(T))" 1 2 3
plot "$dir/fig07a_shear_viscosity_high_T.csv" "mu_s / (rho_s d sqrt(T))" 1 2 3
plot "$dir/fig07b_shear_viscosity_low_T.csv" "mu_s / (rho_s T sqrt(d/g))" 1 2
plot "$dir/fig09a_J0.csv" "J_0 d / (rho_s T^1.5)" 1 2
plot "$dir/fig09b_Jcoll_g.csv" "J_coll,g d^2 / (rho_s T^2 sqrt(d/g))" 1 2
plot "$dir/fig10b_Ju.csv" "J_u / (rho_s T)" 0 2
plot "$dir/fig14_cohesive_pressure.csv" "(d^2/F_coh^max)(p - rho_s H T)" 0 2
plot "$dir/fig16b_yield_stress.csv" "(d^2/F_coh^max) tau_y" 1 2
echo "plots: $dir/*.png"
