# gnuplot script written by cgcm figures; run in this folder: gnuplot fig16a.gp
set datafile separator ','
set datafile missing 'nan'
set terminal pngcairo size 900,650 noenhanced font ',11'
set output 'fig16a.png'
set title 'Fig. 16(a): scaled excess shear stress vs phi at different T, Bo* = 960'
set xlabel 'phi'
set ylabel '(d^2/F_coh^max)(mu_s - mu_s^*) gammadot'
set logscale y
set format y '%g'
set key outside right top box
set grid
set bars small
plot 'fig16a.csv' using (column(2)):((abs(column(1)-0)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 1 title 'T/v_t^2 = 1.1e-08', \
     'fig16a.csv' using (column(2)):((abs(column(1)-1)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 2 title 'T/v_t^2 = 1.7e-08', \
     'fig16a.csv' using (column(2)):((abs(column(1)-2)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 3 title 'T/v_t^2 = 2.5e-08', \
     'fig16a.csv' using (column(2)):((abs(column(1)-3)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 4 title 'T/v_t^2 = 3.9e-08', \
     'fig16a.csv' using (column(2)):((abs(column(1)-4)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 5 title 'T/v_t^2 = 6.2e-08', \
     'fig16a.csv' using (column(2)):((abs(column(1)-5)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 6 title 'T/v_t^2 = 9.5e-08', \
     'fig16a.csv' using (column(2)):((abs(column(1)-6)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 7 title 'T/v_t^2 = 1.5e-07', \
     'fig16a.csv' using (column(2)):((abs(column(1)-7)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 8 title 'T/v_t^2 = 2.3e-07', \
     'fig16a.csv' using (column(2)):((abs(column(1)-8)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 1 title 'T/v_t^2 = 3.7e-07', \
     'fig16a.csv' using (column(2)):((abs(column(1)-9)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 2 title 'T/v_t^2 = 5.8e-07', \
     'fig16a.csv' using (column(2)):((abs(column(1)-10)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 3 title 'T/v_t^2 = 9.1e-07', \
     'fig16a.csv' using (column(2)):((abs(column(1)-11)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 4 title 'T/v_t^2 = 1.4e-06', \
     'fig16a.csv' using (column(2)):((abs(column(1)-12)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 5 title 'T/v_t^2 = 2.2e-06', \
     'fig16a.csv' using (column(2)):((abs(column(1)-13)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 6 title 'T/v_t^2 = 3.5e-06', \
     'fig16a.csv' using (column(2)):((abs(column(1)-14)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 7 title 'T/v_t^2 = 5.4e-06', \
     'fig16a.csv' using (column(2)):((abs(column(1)-15)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 8 title 'T/v_t^2 = 8.3e-06', \
     'fig16a.csv' using (column(2)):((abs(column(1)-16)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 1 title 'T/v_t^2 = 1.3e-05', \
     'fig16a.csv' using (column(2)):((abs(column(1)-17)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 2 title 'T/v_t^2 = 2e-05', \
     'fig16a.csv' using (column(2)):((abs(column(1)-18)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 3 title 'T/v_t^2 = 3.2e-05'
