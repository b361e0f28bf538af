# gnuplot script written by cgcm figures; run in this folder: gnuplot fig19a.gp
set datafile separator ','
set datafile missing 'nan'
set terminal pngcairo size 900,650 noenhanced font ',11'
set output 'fig19a.png'
set title 'Fig. 19(a): pressure scaled by granular temperature vs phi, Wen & Yu and Beetstra drag'
set xlabel 'phi'
set ylabel 'p / (rho_s T)'
set logscale y
set format y '%g'
set key outside right top box
set grid
set bars small
plot 'fig19a.csv' using (column(2)):((abs(column(1)-0)<0.5)?column(3):NaN):(column(4)) with yerrorbars pt 7 ps 1.1 lc 1 title 'W-Y, d = 75 um', \
     'fig19a.csv' using (column(2)):((abs(column(1)-1)<0.5)?column(3):NaN):(column(4)) with yerrorbars pt 7 ps 1.1 lc 2 title 'B, d = 145 um', \
     'fig19a_curves.csv' using (column(2)):((abs(column(1)-0)<0.5)?column(3):NaN) with lines lw 2 dt 2 lc 0 title 'eq. (3.5)'
