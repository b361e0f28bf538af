# gnuplot script written by cgcm figures; run in this folder: gnuplot fig03a.gp
set datafile separator ','
set datafile missing 'nan'
set terminal pngcairo size 900,650 noenhanced font ',11'
set output 'fig03a.png'
set title 'Fig. 3(a): dimensionless pressure vs dimensionless granular temperature'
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
plot 'fig03a.csv' using (column(3)):((abs(column(1)-0)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 1 title 'phi = 0.105', \
     'fig03a_curves.csv' using (column(2)):((abs(column(1)-100)<0.5)?column(3):NaN) with lines lw 2 dt 3 lc 1 title 'eq. (3.4), phi = 0.105', \
     'fig03a.csv' using (column(3)):((abs(column(1)-1)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 2 title 'phi = 0.195', \
     'fig03a_curves.csv' using (column(2)):((abs(column(1)-101)<0.5)?column(3):NaN) with lines lw 2 dt 3 lc 2 title 'eq. (3.4), phi = 0.195', \
     'fig03a_curves.csv' using (column(2)):((abs(column(1)-99)<0.5)?column(3):NaN) with lines lw 2 dt 2 lc 0 title 'slope 1'
