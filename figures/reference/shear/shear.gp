set datafile separator ','
set datafile columnheaders
set datafile missing 'nan'
set terminal pngcairo size 1200,500 noenhanced font ',11'
set output 'shear.png'
set multiplot layout 1,2 title 'Homogeneous simple shear (Lees-Edwards, no gas) against Table 2 - beyond the paper'
set grid; set key top left; set xlabel 'phi'; set ylabel 'measured / model at the measured T'
set yrange [0:1.6]
plot 'shear_table.csv' using (column('Bo')==0?column('phi'):NaN):(column('p_ratio')):(column('p_ratio_se')) with yerrorbars pt 7 title 'p / eq. (3.5)', '' using (column('Bo')==0?column('phi')+0.004:NaN):(column('mu_ratio_3_10')):(column('mu_ratio_se')) with yerrorbars pt 5 title 'mu_s / eq. (3.10)', 1 dt 2 lc 0 notitle
set xlabel 'imposed shear rate [1/s]  (Bo* = 960 at 100/s: shear-banded)'; set logscale x; set xrange [50:2000]
plot 'shear_table.csv' using (column('Bo')>0 && column('Bo')<500?column('rate_1_s')*0.97:NaN):(column('tau_ratio_3_29')):(column('tau_ratio_se')) with yerrorbars pt 7 title 'tau / eq. (3.29), Bo* = 96', '' using (column('Bo')>500?column('rate_1_s')*1.03:NaN):(column('tau_ratio_3_29')):(column('tau_ratio_se')) with yerrorbars pt 5 title 'tau / eq. (3.29), Bo* = 960', 1 dt 2 lc 0 notitle
unset multiplot
