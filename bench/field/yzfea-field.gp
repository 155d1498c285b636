# The figure of docs/radiation.md "A FEA diaphragm's own field":
#   msspice run netlists/microspeaker-fea-field.cir -o field.csv
#   gnuplot -e "csv='field.csv'; out='docs/microspeaker-fea-field.png'" bench/field/yzfea-field.gp
set terminal pngcairo size 1000,760 font ",10"
set output out
set datafile separator ","
set key autotitle columnhead left top font ",9"
set logscale x
set grid
set xrange [100:20000]
set multiplot layout 2,1
set ylabel "SPL at 0.1 m (dB re 20 uPa)"
set title "on the axis and at 60 degrees: the piston of the same volume velocity, the diaphragm's own field (piston air load, Rayleigh air load)"
plot csv u 1:2 w l lw 2 t "piston, axis", csv u 1:3 w l lw 2 t "own field, axis", csv u 1:4 w l lw 2 dt 2 t "own field + Rayleigh load, axis", \
     csv u 1:5 w l lw 2 t "piston, 60 deg", csv u 1:6 w l lw 2 t "own field, 60 deg", csv u 1:7 w l lw 2 dt 2 t "own field + Rayleigh load, 60 deg"
set ylabel "dB"
set title "sound power level (dB re 1 pW) and directivity index (dB, plus 40 to share the axis)"
plot csv u 1:8 w l lw 2 t "SWL piston", csv u 1:9 w l lw 2 t "SWL own field", csv u 1:10 w l lw 2 dt 2 t "SWL own + Rayleigh load", \
     csv u 1:($11+40) w l lw 2 t "DI+40 piston", csv u 1:($12+40) w l lw 2 t "DI+40 own field", csv u 1:($13+40) w l lw 2 dt 2 t "DI+40 own + Rayleigh load"
unset multiplot
