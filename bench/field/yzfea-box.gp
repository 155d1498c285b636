# The figure of docs/radiation.md "A diaphragm on an enclosure":
#   msspice run netlists/microspeaker-fea-box.cir -o box.csv
#   gnuplot -e "csv='box.csv'; out='docs/microspeaker-fea-box.png'" bench/field/yzfea-box.gp
set terminal pngcairo size 1000,760 font ",10"
set output out
set datafile separator ","
set key autotitle columnhead left top font ",9"
set logscale x
set grid
set xrange [200:20000]
set multiplot layout 2,1
set ylabel "SPL at 0.1 m (dB re 20 uPa)"
set title "the diaphragm's own field on the box, the piston of its area on the box, the diaphragm in an infinite baffle"
plot csv u 1:2 w l lw 2 t "own field on the box, axis", csv u 1:3 w l lw 2 dt 2 t "piston on the box, axis", \
     csv u 1:4 w l lw 1 t "own field in the baffle, axis", \
     csv u 1:5 w l lw 2 t "own field on the box, 60 deg", csv u 1:6 w l lw 2 dt 2 t "piston on the box, 60 deg", \
     csv u 1:8 w l lw 2 t "own field on the box, 150 deg", csv u 1:9 w l lw 2 dt 2 t "piston on the box, 150 deg"
set ylabel "dB"
set title "sound power level (dB re 1 pW) and directivity index (dB, plus 40 to share the axis)"
plot csv u 1:10 w l lw 2 t "SWL own, box", csv u 1:11 w l lw 2 dt 2 t "SWL piston, box", csv u 1:12 w l lw 1 t "SWL own, baffle", \
     csv u 1:($13+40) w l lw 2 t "DI+40 own, box", csv u 1:($14+40) w l lw 2 dt 2 t "DI+40 piston, box", \
     csv u 1:($15+40) w l lw 1 t "DI+40 own, baffle"
unset multiplot
