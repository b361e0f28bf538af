# gnuplot script written by cgcm figures; run in this folder: gnuplot fig17.gp
set datafile separator ','
set datafile missing 'nan'
set terminal pngcairo size 900,650 noenhanced font ',11'
set output 'fig17.png'
set title 'Fig. 17: dimensionless PTE production vs dimensionless T at div u_s = 0, Bo* = 960'
set xlabel 'T / v_t^2'
set ylabel '-sigma:grad(u_s) d / (rho_s v_t^3)'
set logscale x
set format x '10^{%L}'
set format x '%g'
set logscale y
set format y '%g'
set key outside right top box
set grid
set bars small
plot 
