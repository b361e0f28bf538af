# gnuplot script written by cgcm figures; run in this folder: gnuplot fig21.gp
set datafile separator ','
set datafile missing 'nan'
set terminal pngcairo size 900,650 noenhanced font ',11'
set output 'fig21.png'
set title 'Fig. 21: samples per snapshot for a given local T and phi'
set xlabel 'phi'
set ylabel 'T / v_t^2'
set logscale y
set format y '%g'
set key outside right top box
set grid
set bars small
plot 'fig21.csv' using (column(4)):(column(5)):(column(6)) with points pt 5 ps 2.2 lc palette title 'samples per snapshot (colour)'
