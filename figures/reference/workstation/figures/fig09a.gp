# gnuplot script written by cgcm figures; run in this folder: gnuplot fig09a.gp
set datafile separator ','
set datafile missing 'nan'
set terminal pngcairo size 900,650 noenhanced font ',11'
set output 'fig09a.png'
set title 'Fig. 9(a): scaled PTE production vs phi, high-T regime'
set xlabel 'phi'
set ylabel '-sigma:grad(u_s) d / (rho_s T^1.5)'
set logscale y
set format y '%g'
set key outside right top box
set grid
set bars small
plot 'fig09a.csv' using (column(2)):((abs(column(1)-0)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 1 title 'Fr_p = 65, <phi> = 0.1 (Fr65_phi0.1)', \
     'fig09a.csv' using (column(2)):((abs(column(1)-1)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 2 title 'Fr_p = 19, <phi> = 0.1 (Fr19_phi0.1)', \
     'fig09a.csv' using (column(2)):((abs(column(1)-2)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 3 title 'Fr_p = 286, <phi> = 0.1 (Fr286_phi0.1)', \
     'fig09a.csv' using (column(2)):((abs(column(1)-3)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 4 title 'Fr_p = 798, <phi> = 0.1 (Fr799_phi0.1)', \
     'fig09a.csv' using (column(2)):((abs(column(1)-4)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 5 title 'Fr_p = 65, <phi> = 0.3 (Fr65_phi0.3)', \
     'fig09a.csv' using (column(2)):((abs(column(1)-5)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 6 title 'Fr_p = 286, <phi> = 0.3 (Fr286_phi0.3)', \
     'fig09a.csv' using (column(2)):((abs(column(1)-6)<0.5)?column(4):NaN):(column(5)) with yerrorbars pt 7 ps 1.1 lc 7 title 'Fr_p = 19, <phi> = 0.3 (Fr19_phi0.3)', \
     'fig09a_curves.csv' using (column(2)):((abs(column(1)-0)<0.5)?column(3):NaN) with lines lw 2 dt 2 lc 0 title 'eq. (3.15)'
