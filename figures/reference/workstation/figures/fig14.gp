# gnuplot script written by cgcm figures; run in this folder: gnuplot fig14.gp
set datafile separator ','
set datafile missing 'nan'
set terminal pngcairo size 900,650 noenhanced font ',11'
set output 'fig14.png'
set title 'Fig. 14: scaled pressure contributed from cohesion vs phi (low T)'
set xlabel 'phi'
set ylabel '(d^2 / F_coh^max) (p - rho_s H(phi) T)'
set key outside right top box
set grid
set bars small
plot 'fig14.csv' using (column(2)):((abs(column(1)-0)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 1 title 'Fr_p = 65, <phi> = 0.3, Bo* = 961 (Fr65_phi0.3_Bo960)', \
     'fig14.csv' using (column(2)):((abs(column(1)-1)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 2 title 'Fr_p = 65, <phi> = 0.3, Bo* = 96 (Fr65_phi0.3_Bo96)', \
     'fig14_curves.csv' using (column(2)):((abs(column(1)-0)<0.5)?column(3):NaN) with lines lw 2 dt 1 lc 0 title 'eq. (3.26)', \
     'fig14_curves.csv' using (column(2)):((abs(column(1)-1)<0.5)?column(3):NaN) with lines lw 2 dt 2 lc 0 title 'eq. (3.27)'
