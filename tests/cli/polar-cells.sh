#!/bin/sh
# msspice plot --polar draws each variant and each frequency as a cell
# centred on its angle and its frequency (edges half way between
# neighbours, in log frequency; the ends half a step out): a pattern symmetric in angle is a
# symmetric map, the last angle and the last frequency are drawn, and the
# axes span the cells; the same whichever way the angle is stepped.
set -u
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
for dir in up down; do
    if [ $dir = up ]; then st='.step param ang -90 90 30'; else st='.step param ang 90 -90 -30'; fi
    cat > "$t/d.cir" <<EOD
a baffled piston heard over a half circle
.param ang=0
I1 0 1 ac 1m
YRADIATOR w 1 0 a=0.1 model=exact
$st
.ac list 100 1k 4k
.print ac spl(w,r=2,angle={ang})
.end
EOD
    $MSSPICE run "$t/d.cir" -o "$t/d.csv" || exit 1
    $MSSPICE plot "$t/d.csv" --polar --script "$t/p.gp" -o "$t/p.png" || exit 1
    grep -qx 'set yrange \[-105:105\]' "$t/p.gp" && grep -q 'set xrange \[31.6227766:8000\]' "$t/p.gp" ||
        { echo "FAIL: $dir: the axes do not span the cells"; grep range "$t/p.gp"; exit 1; }
    # the levels re the axis, by variant (rows of the table) and by cell
    # (the first corner of each cell of the grid written for gnuplot)
    awk -F, -v dir=$dir 'NR == FNR { if (FNR > 1) { a = $1 + 0; f = $2 + 0; lv[a, f] = $3; if (a == 0) ax[f] = $3 } next }
        NF == 3 { e[++n] = $0 }
        END {
            for (i = 1; i <= n; i++) { split(e[i], x, " "); fe[i] = x[1]; ae[i] = x[2]; z[i] = x[3] }
            # 7 angles and 3 frequencies: 8 rows of 4 edges
            if (n != 32) { print "FAIL: " dir ": " n " grid points, want 32"; exit 1 }
            split("100 1000 4000", fr, " ")
            bad = 0
            for (v = 0; v < 7; v++) for (k = 0; k < 3; k++) {
                i = v * 4 + k + 1
                ac = (ae[i] + ae[i + 4]) / 2; f = fr[k + 1]
                lo = k ? sqrt(fr[k] * f) : f * sqrt(f / fr[2]); d = fe[i] / lo - 1; if (d < 0) d = -d
                if (d > 1e-9) { print "FAIL: " dir ": cell " v "," k " starts at " fe[i] " Hz, want " lo; bad = 1 }
                a = sprintf("%.0f", ac) + 0
                if (!((a, f) in lv)) { print "FAIL: " dir ": cell centred at " ac " degrees is no variant"; bad = 1; continue }
                w = lv[a, f] - ax[f]; d = z[i] - w; if (d < 0) d = -d
                if (d > 1e-7) { print "FAIL: " dir ": cell " a " deg " f " Hz is " z[i] ", want " w; bad = 1 }
                m = lv[-a, f] - ax[f]; d = z[i] - m; if (d < 0) d = -d
                if (d > 1e-7) { print "FAIL: " dir ": cell " a " deg " f " Hz is " z[i] ", its mirror " m; bad = 1 }
            }
            exit bad
        }' FS=, "$t/d.csv" FS=' ' "$t/p.gp.polar.dat" || exit 1
done
echo pass
