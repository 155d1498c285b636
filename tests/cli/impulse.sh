#!/bin/sh
# msspice run --impulse: what it refuses (no complex quantity, two outputs
# to standard output), a driver that is singular at 0 Hz (its value there
# from the grid's first points, no message), measured curves beyond their
# files on the grid, msspice plot's time axis; and a deviation whose band
# leaves its target's file, which the measure reports as not found.
set -u
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
cat > "$t/drv.cir" <<'EOD'
a woofer in a box, its pressure and excursion
V1 1 0 AC 2.83
YDRIVER d 1 0 f b re=5.6 le=0.5m bl=7 mmd=14m cms=1m rms=1 a=0.065
YRADIATOR front f 0 a=0.065
YCAVITY box b 0 v=10m
.ac dec 20 10 250
.print ac spl(front) x(d) pin(d)
.end
EOD
$MSSPICE run "$t/drv.cir" -o /dev/null --impulse "$t/imp.csv" 2> "$t/err" && [ ! -s "$t/err" ] || { cat "$t/err"; exit 1; }
[ "$(head -1 "$t/imp.csv")" = "time,impulse(spl(front)),step(spl(front)),impulse(x(d)),step(x(d))" ] || { head -1 "$t/imp.csv"; exit 1; }
# the pressure's step returns to 0 (its value at 0 Hz); the excursion's to the static 2.83 V Bl/(Re k), k the suspension and the box
/usr/bin/python3 - "$t/imp.csv" <<'PY' || exit 1
import csv, math, sys
rows = [[float(x) for x in r] for r in list(csv.reader(open(sys.argv[1])))[1:]]
peak = max(abs(r[2]) for r in rows)
assert abs(rows[-1][2]) < 1e-3 * peak, (rows[-1][2], peak)
k = 1 / 1e-3 + 1.2041 * 343.23 ** 2 * (math.pi * 0.065 ** 2) ** 2 / 10e-3
want = 2.83 * 7 / (5.6 * k)
assert abs(rows[-1][4] - want) < 2e-3 * want, (rows[-1][4], want)
PY
sed 's/^.print.*/.print ac pin(d)/' "$t/drv.cir" > "$t/real.cir"
$MSSPICE run "$t/real.cir" -o /dev/null --impulse "$t/x.csv" 2> "$t/err"; [ $? -eq 2 ] || exit 1
grep -q "error: --impulse: no printed quantity has a complex value" "$t/err" || { cat "$t/err"; exit 1; }
$MSSPICE run "$t/drv.cir" -o - --impulse - > /dev/null 2> "$t/err"; [ $? -eq 2 ] || exit 1
grep -q "two outputs ask for standard output" "$t/err" || { cat "$t/err"; exit 1; }
# measured curves on the grid, far beyond their files: no message
printf '20 8 0\n1000 8 0\n20000 8 0\n' > "$t/z.zma"
printf '20 80 0\n1000 86 -30\n20000 85 -200\n' > "$t/r.frd"
printf '* target\n100 85\n10000 85\n' > "$t/t.txt"
cat > "$t/meas.cir" <<EOD
measured
V1 1 0 AC 2.83
YTABLE z 1 0 file=$t/z.zma
YFRD w 1 0 file=$t/r.frd
.ac dec 10 20 20k
.print ac spl(w) i(v1)
.target t file=$t/t.txt
.meas ac inside DEV spl(w) TARGET=t FROM=100 TO=1k
.meas ac beyond DEV spl(w) TARGET=t FROM=50 TO=1k
.end
EOD
$MSSPICE run "$t/meas.cir" -o /dev/null --impulse "$t/m.csv" 2> "$t/err" && [ ! -s "$t/err" ] || { cat "$t/err"; exit 1; }
$MSSPICE run "$t/meas.cir" -o /dev/null --meas "$t/m.meas" 2> "$t/err" || exit 1
grep -q "warning: measure 'beyond' not found: its band reaches beyond its target's file" "$t/err" || { cat "$t/err"; exit 1; }
# plot: a time axis in ms around the impulses; sweeps and time responses apart
$MSSPICE plot "$t/imp.csv" -o "$t/p.png" --script "$t/p.gp" || exit 1
grep -q "set xlabel 'time (ms)'" "$t/p.gp" && grep -q "set ylabel 'pressure impulse (Pa/s)'" "$t/p.gp" &&
    grep -q "set xrange \[" "$t/p.gp" && grep -q "using (\$1\*1000):2" "$t/p.gp" || { cat "$t/p.gp"; exit 1; }
$MSSPICE run "$t/drv.cir" -o "$t/sweep.csv" || exit 1
$MSSPICE plot "$t/sweep.csv" "$t/imp.csv" -o "$t/q.png" 2> "$t/err"; [ $? -eq 2 ] || exit 1
grep -q "sweeps and time responses do not share axes" "$t/err" || { cat "$t/err"; exit 1; }
echo ok
