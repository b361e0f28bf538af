# gnuplot script written by cgcm figures; run in this folder: gnuplot fig15b.gp
set datafile separator ','
set datafile missing 'nan'
set terminal pngcairo size 900,650 noenhanced font ',11'
set output 'fig15b.png'
set title 'Fig. 15: dimensionless shear stress vs dimensionless T, Bo* = 960'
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
plot 
