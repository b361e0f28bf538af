# gnuplot script written by cgcm figures; run in this folder: gnuplot fig19b.gp
set datafile separator ','
set datafile missing 'nan'
set terminal pngcairo size 900,650 noenhanced font ',11'
set output 'fig19b.png'
set title 'Fig. 19(b): shear viscosity vs granular temperature, Wen & Yu and Beetstra drag'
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
plot 'fig19b.csv' using (column(3)):((abs(column(1)-0)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 1 title 'W-Y, phi = 0.105', \
     'fig19b.csv' using (column(3)):((abs(column(1)-1)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 2 title 'W-Y, phi = 0.195', \
     'fig19b.csv' using (column(3)):((abs(column(1)-2)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 3 title 'W-Y, phi = 0.315', \
     'fig19b.csv' using (column(3)):((abs(column(1)-10)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 6 ps 1.1 lc 1 title 'B, phi = 0.105', \
     'fig19b.csv' using (column(3)):((abs(column(1)-11)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 6 ps 1.1 lc 2 title 'B, phi = 0.195'
