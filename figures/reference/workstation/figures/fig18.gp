# gnuplot script written by cgcm figures; run in this folder: gnuplot fig18.gp
set datafile separator ','
set datafile missing 'nan'
set terminal pngcairo size 900,650 noenhanced font ',11'
set output 'fig18.png'
set title 'Fig. 18: normal stress components scaled by the trace of the stress vs phi'
set xlabel 'phi'
set ylabel 'sigma_ii / ((1/3) tr sigma)'
set key outside right top box
set grid
set bars small
plot 'fig18.csv' using (column(3)):((abs(column(1)-0)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 6 ps 1.1 lc 1 title 'Fr_p = 65, <phi> = 0.1 (Fr65_phi0.1), sigma_xx', \
     'fig18.csv' using (column(3)):((abs(column(1)-1)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 6 ps 1.1 lc 2 title 'Fr_p = 65, <phi> = 0.1 (Fr65_phi0.1), sigma_yy', \
     'fig18.csv' using (column(3)):((abs(column(1)-2)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 3 title 'Fr_p = 65, <phi> = 0.1 (Fr65_phi0.1), sigma_zz', \
     'fig18.csv' using (column(3)):((abs(column(1)-3)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 6 ps 1.1 lc 1 title 'Fr_p = 65, <phi> = 0.3 (Fr65_phi0.3), sigma_xx', \
     'fig18.csv' using (column(3)):((abs(column(1)-4)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 6 ps 1.1 lc 2 title 'Fr_p = 65, <phi> = 0.3 (Fr65_phi0.3), sigma_yy', \
     'fig18.csv' using (column(3)):((abs(column(1)-5)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 3 title 'Fr_p = 65, <phi> = 0.3 (Fr65_phi0.3), sigma_zz'
