# gnuplot script written by cgcm figures; run in this folder: gnuplot fig20.gp
set datafile separator ','
set datafile missing 'nan'
set terminal pngcairo size 900,650 noenhanced font ',11'
set output 'fig20.png'
set title 'Fig. 20: pressure scaled by granular temperature vs phi for mapping mesh sizes'
set xlabel 'phi'
set ylabel 'p / (rho_s T)'
set logscale y
set format y '%g'
set key outside right top box
set grid
set bars small
plot 'fig20.csv' using (column(3)):((abs(column(1)-0)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 1 title 'mesh 3 d', \
     'fig20.csv' using (column(3)):((abs(column(1)-1)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 2 title 'mesh 4 d', \
     'fig20.csv' using (column(3)):((abs(column(1)-2)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 3 title 'mesh 5 d', \
     'fig20_curves.csv' using (column(2)):((abs(column(1)-0)<0.5)?column(3):NaN) with lines lw 2 dt 2 lc 0 title 'Lun et al. (1984)'
