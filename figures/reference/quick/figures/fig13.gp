# gnuplot script written by cgcm figures; run in this folder: gnuplot fig13.gp
set datafile separator ','
set datafile missing 'nan'
set terminal pngcairo size 900,650 noenhanced font ',11'
set output 'fig13.png'
set title 'Fig. 13: average coordination number vs dimensionless granular temperature, Bo* = 960'
set xlabel 'T / v_t^2'
set ylabel 'Z'
set logscale x
set format x '10^{%L}'
set format x '%g'
set key outside right top box
set grid
set bars small
plot 
