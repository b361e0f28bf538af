# gnuplot script written by cgcm figures; run in this folder: gnuplot fig05b.gp
set datafile separator ','
set datafile missing 'nan'
set terminal pngcairo size 900,650 noenhanced font ',11'
set output 'fig05b.png'
set title 'Fig. 5(b): bulk viscosity scaled by granular temperature vs local particle volume fraction'
set xlabel 'phi'
set ylabel 'mu_b / (rho_s d sqrt(T))'
set logscale y
set format y '%g'
set key outside right top box
set grid
set bars small
plot 'fig05b.csv' using (column(2)):((abs(column(1)-0)<0.5)?column(5):NaN):(column(6)) with yerrorbars pt 7 ps 1.1 lc 1 title 'Fr_p = 65, <phi> = 0.1 (Fr65_phi0.1), compaction', \
     'fig05b.csv' using (column(2)):((abs(column(1)-1)<0.5)?column(5):NaN):(column(6)) with yerrorbars pt 6 ps 1.1 lc 1 title 'Fr_p = 65, <phi> = 0.1 (Fr65_phi0.1), dilation', \
     'fig05b.csv' using (column(2)):((abs(column(1)-2)<0.5)?column(5):NaN):(column(6)) with yerrorbars pt 7 ps 1.1 lc 2 title 'Fr_p = 19, <phi> = 0.1 (Fr19_phi0.1), compaction', \
     'fig05b.csv' using (column(2)):((abs(column(1)-3)<0.5)?column(5):NaN):(column(6)) with yerrorbars pt 6 ps 1.1 lc 2 title 'Fr_p = 19, <phi> = 0.1 (Fr19_phi0.1), dilation', \
     'fig05b.csv' using (column(2)):((abs(column(1)-4)<0.5)?column(5):NaN):(column(6)) with yerrorbars pt 7 ps 1.1 lc 3 title 'Fr_p = 286, <phi> = 0.1 (Fr286_phi0.1), compaction', \
     'fig05b.csv' using (column(2)):((abs(column(1)-5)<0.5)?column(5):NaN):(column(6)) with yerrorbars pt 6 ps 1.1 lc 3 title 'Fr_p = 286, <phi> = 0.1 (Fr286_phi0.1), dilation', \
     'fig05b.csv' using (column(2)):((abs(column(1)-6)<0.5)?column(5):NaN):(column(6)) with yerrorbars pt 7 ps 1.1 lc 4 title 'Fr_p = 798, <phi> = 0.1 (Fr799_phi0.1), compaction', \
     'fig05b.csv' using (column(2)):((abs(column(1)-7)<0.5)?column(5):NaN):(column(6)) with yerrorbars pt 6 ps 1.1 lc 4 title 'Fr_p = 798, <phi> = 0.1 (Fr799_phi0.1), dilation', \
     'fig05b.csv' using (column(2)):((abs(column(1)-8)<0.5)?column(5):NaN):(column(6)) with yerrorbars pt 7 ps 1.1 lc 5 title 'Fr_p = 65, <phi> = 0.3 (Fr65_phi0.3), compaction', \
     'fig05b.csv' using (column(2)):((abs(column(1)-9)<0.5)?column(5):NaN):(column(6)) with yerrorbars pt 6 ps 1.1 lc 5 title 'Fr_p = 65, <phi> = 0.3 (Fr65_phi0.3), dilation', \
     'fig05b.csv' using (column(2)):((abs(column(1)-10)<0.5)?column(5):NaN):(column(6)) with yerrorbars pt 7 ps 1.1 lc 6 title 'Fr_p = 286, <phi> = 0.3 (Fr286_phi0.3), compaction', \
     'fig05b.csv' using (column(2)):((abs(column(1)-11)<0.5)?column(5):NaN):(column(6)) with yerrorbars pt 6 ps 1.1 lc 6 title 'Fr_p = 286, <phi> = 0.3 (Fr286_phi0.3), dilation', \
     'fig05b.csv' using (column(2)):((abs(column(1)-12)<0.5)?column(5):NaN):(column(6)) with yerrorbars pt 7 ps 1.1 lc 7 title 'Fr_p = 19, <phi> = 0.3 (Fr19_phi0.3), compaction', \
     'fig05b.csv' using (column(2)):((abs(column(1)-13)<0.5)?column(5):NaN):(column(6)) with yerrorbars pt 6 ps 1.1 lc 7 title 'Fr_p = 19, <phi> = 0.3 (Fr19_phi0.3), dilation', \
     'fig05b_curves.csv' using (column(2)):((abs(column(1)-100)<0.5)?column(3):NaN) with lines lw 2 dt 1 lc 0 title 'eq. (3.8), alpha = 1.5', \
     'fig05b_curves.csv' using (column(2)):((abs(column(1)-101)<0.5)?column(3):NaN) with lines lw 2 dt 2 lc 0 title 'eq. (3.8), alpha = 1'
