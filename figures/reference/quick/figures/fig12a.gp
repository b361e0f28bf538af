# gnuplot script written by cgcm figures; run in this folder: gnuplot fig12a.gp
set datafile separator ','
set datafile missing 'nan'
set terminal pngcairo size 900,650 noenhanced font ',11'
set output 'fig12a.png'
set title 'Fig. 12(a): dimensionless pressure vs dimensionless T, Bo* = 960'
set xlabel 'T / v_t^2'
set ylabel 'p / (rho_s v_t^2)'
set logscale x
set format x '10^{%L}'
set format x '%g'
set logscale y
set format y '%g'
set key outside right top box
set grid
set bars small
plot 
