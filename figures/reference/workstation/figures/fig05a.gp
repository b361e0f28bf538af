# gnuplot script written by cgcm figures; run in this folder: gnuplot fig05a.gp
set datafile separator ','
set datafile missing 'nan'
set terminal pngcairo size 900,650 noenhanced font ',11'
set output 'fig05a.png'
set title 'Fig. 5(a): dimensionless bulk viscosity vs dimensionless granular temperature'
set xlabel 'T / v_t^2'
set ylabel 'mu_b / (rho_s d v_t)'
set logscale x
set format x '10^{%L}'
set format x '%g'
set logscale y
set format y '%g'
set key outside right top box
set grid
set bars small
plot 'fig05a.csv' using (column(4)):((abs(column(1)-0)<0.5)?column(5):NaN):(column(6)) with yerrorbars pt 7 ps 1.1 lc 1 title 'phi = 0.315, compaction', \
     'fig05a.csv' using (column(4)):((abs(column(1)-1)<0.5)?column(5):NaN):(column(6)) with yerrorbars pt 6 ps 1.1 lc 1 title 'phi = 0.315, dilation', \
     'fig05a.csv' using (column(4)):((abs(column(1)-2)<0.5)?column(5):NaN):(column(6)) with yerrorbars pt 7 ps 1.1 lc 2 title 'phi = 0.435, compaction', \
     'fig05a.csv' using (column(4)):((abs(column(1)-3)<0.5)?column(5):NaN):(column(6)) with yerrorbars pt 6 ps 1.1 lc 2 title 'phi = 0.435, dilation'
