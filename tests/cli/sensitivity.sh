#!/bin/sh
# Normalized sensitivity d ln m / d ln p by the .step idiom of
# msspice-netlist(5): step p to (1 -+ h) p0, and a measure
# (m - ref(m))/ref(m) / ((p - p0)/p0) in each variant; the two one-sided
# values' mean is the central difference. On the closed box (Small's model:
# fc = fs sqrt(1 + Vas/Vb), so d ln fc / d ln Vb = -alpha/(2 (1 + alpha)),
# alpha = Vas/Vb = 3.2586 at Vb = 2 cm^3, -0.38262) the measured fc's
# sensitivity agrees within 0.5 % (the coil inductance and radiation
# resistance move fc by 0.2 %, netlists/closed-box-step.cir).
set -eu
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
sed -e 's/^\.step param vb list .*/.param vb0=2u h=1e-3\n.step param vb list {vb0*(1-h)} {vb0*(1+h)}/' \
    -e 's/^\.end$/.meas ac s_fc PARAM={(fc - ref(fc))\/ref(fc) \/ ((vb - vb0)\/vb0)}\n.end/' \
    netlists/closed-box-step.cir > "$t/sens.cir"
grep -q 's_fc' "$t/sens.cir" && grep -q 'vb0\*(1+h)' "$t/sens.cir"
$MSSPICE run "$t/sens.cir" --meas "$t/s.csv" -o /dev/null --digits 16 2> /dev/null
python3 - "$t/s.csv" <<'PY'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 2
s = sum(float(r["s_fc"]) for r in rows) / 2
sd = math.pi * 0.01 ** 2
alpha = 1.21 * 343 ** 2 * sd * sd * 4.63863e-4 / 2e-6
want = -alpha / (2 * (1 + alpha))
assert abs(s / want - 1) < 0.005, (s, want)
print("d ln fc / d ln Vb = %.5f (Small: %.5f)" % (s, want))
PY
echo pass
