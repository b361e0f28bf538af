# gnuplot script written by cgcm figures; run in this folder: gnuplot fig15a.gp
set datafile separator ','
set datafile missing 'nan'
set terminal pngcairo size 900,650 noenhanced font ',11'
set output 'fig15a.png'
set title 'Fig. 15: dimensionless shear stress vs dimensionless T, non-cohesive'
set xlabel 'T / v_t^2'
set ylabel 'mu_s gammadot / (rho_s v_t^2)'
set logscale x
set format x '10^{%L}'
set format x '%g'
set logscale y
set format y '%g'
set key outside right top box
set grid
set bars small
plot 'fig15a.csv' using (column(3)):((abs(column(1)-1)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 2 title 'phi = 0.195', \
     'fig15a.csv' using (column(3)):((abs(column(1)-1)<0.5)?column(6):NaN) with lines lw 2 dt 3 lc 2 title 'model, phi = 0.195'
