# gnuplot script written by cgcm figures; run in this folder: gnuplot fig17.gp
set datafile separator ','
set datafile missing 'nan'
set terminal pngcairo size 900,650 noenhanced font ',11'
set output 'fig17.png'
set title 'Fig. 17: dimensionless PTE production vs dimensionless T at div u_s = 0, Bo* = 960'
set xlabel 'T / v_t^2'
set ylabel '-sigma:grad(u_s) d / (rho_s v_t^3)'
set logscale x
set format x '10^{%L}'
set format x '%g'
set logscale y
set format y '%g'
set key outside right top box
set grid
set bars small
plot 'fig17.csv' using (column(3)):((abs(column(1)-0)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 1 title 'phi = 0.195', \
     'fig17.csv' using (column(3)):((abs(column(1)-0)<0.5)?column(6):NaN) with lines lw 2 dt 1 lc 1 title 'Table 2 (3.34 family), phi = 0.195', \
     'fig17.csv' using (column(3)):((abs(column(1)-0)<0.5)?column(8):NaN) with lines lw 2 dt 3 lc 1 title 'non-cohesive (3.23), phi = 0.195', \
     'fig17.csv' using (column(3)):((abs(column(1)-1)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 2 title 'phi = 0.315', \
     'fig17.csv' using (column(3)):((abs(column(1)-1)<0.5)?column(6):NaN) with lines lw 2 dt 1 lc 2 title 'Table 2 (3.34 family), phi = 0.315', \
     'fig17.csv' using (column(3)):((abs(column(1)-1)<0.5)?column(8):NaN) with lines lw 2 dt 3 lc 2 title 'non-cohesive (3.23), phi = 0.315', \
     'fig17.csv' using (column(3)):((abs(column(1)-2)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 3 title 'phi = 0.465', \
     'fig17.csv' using (column(3)):((abs(column(1)-2)<0.5)?column(6):NaN) with lines lw 2 dt 1 lc 3 title 'Table 2 (3.34 family), phi = 0.465', \
     'fig17.csv' using (column(3)):((abs(column(1)-2)<0.5)?column(8):NaN) with lines lw 2 dt 3 lc 3 title 'non-cohesive (3.23), phi = 0.465'
