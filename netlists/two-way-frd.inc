* The two-way of two-way-frd.cir and two-way-frd-power.cir: the crossover
* (parameters lw, cw, ct, lt, rs) and the measured drivers (drivers/two-way/).
V1 in 0 AC 2.83
Lw in w {lw}
Cw w 0 {cw}
YTABLE zw w 0 file=drivers/two-way/woofer.zma
YFRD wf w 0 files="drivers/two-way/woofer hor *.frd"
Ct in a {ct}
Lt a 0 {lt}
Rs a t {rs}
YTABLE zt t 0 file=drivers/two-way/tweeter.zma
YFRD tf 0 t files="drivers/two-way/tweeter_*.frd" y=0.14 z=-6m
