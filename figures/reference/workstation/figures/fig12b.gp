# gnuplot script written by cgcm figures; run in this folder: gnuplot fig12b.gp
set datafile separator ','
set datafile missing 'nan'
set terminal pngcairo size 900,650 noenhanced font ',11'
set output 'fig12b.png'
set title 'Fig. 12(b): dimensionless pressure vs dimensionless T, Bo* = 96'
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
plot 'fig12b.csv' using (column(3)):((abs(column(1)-0)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 1 title 'phi = 0.105', \
     'fig12b_curves.csv' using (column(2)):((abs(column(1)-0)<0.5)?column(3):NaN) with lines lw 2 dt 3 lc 1 title 'eq. (3.28), phi = 0.105', \
     'fig12b.csv' using (column(3)):((abs(column(1)-1)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 2 title 'phi = 0.195', \
     'fig12b_curves.csv' using (column(2)):((abs(column(1)-1)<0.5)?column(3):NaN) with lines lw 2 dt 3 lc 2 title 'eq. (3.28), phi = 0.195'
