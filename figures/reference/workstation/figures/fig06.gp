# gnuplot script written by cgcm figures; run in this folder: gnuplot fig06.gp
set datafile separator ','
set datafile missing 'nan'
set terminal pngcairo size 900,650 noenhanced font ',11'
set output 'fig06.png'
set title 'Fig. 6: dimensionless shear viscosity vs dimensionless granular temperature, phi = 0.465'
set xlabel 'T / v_t^2'
set ylabel 'mu_s / (rho_s d v_t)'
set logscale x
set format x '10^{%L}'
set format x '%g'
set logscale y
set format y '%g'
set key outside right top box
set grid
set bars small
plot 'fig06.csv' using (column(4)):((abs(column(1)-0)<0.5)?column(5):NaN):(column(6)) with yerrorbars pt 7 ps 1.1 lc 1 title 'u_slip/v_t = 0.0884', \
     'fig06_curves.csv' using (column(2)):((abs(column(1)-98)<0.5)?column(3):NaN) with lines lw 2 dt 2 lc 0 title 'slope 1'
