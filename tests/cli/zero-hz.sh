#!/bin/sh
# 0 Hz as an AC point (.ac lin from 0, .ac list 0): C open, L short, the
# source phase kept; an element whose impedance is singular at DC is an
# error naming it, and so is a node that only capacitors hold. And the
# one-point sweeps: .ac dec 1 1k 1k is one row (ngspice 39 writes none).
set -u
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
cat > "$t/rlc.cir" <<'EOD'
dc point
V1 in 0 AC 1 30
R1 in a 1k
L1 a b 10m
R2 b 0 1.2k
C1 b 0 1u
.ac list 0 100
.print ac vr(b) vi(b) ir(v1)
.end
EOD
$MSSPICE run "$t/rlc.cir" --digits 15 -o "$t/out.csv" 2> "$t/err" && [ ! -s "$t/err" ] || { cat "$t/err"; exit 1; }
# at 0 Hz: v(b) = 1.2/2.2 at 30 degrees, i(v1) = -v(in)/2.2k
python3 - "$t/out.csv" <<'EOP' || exit 1
import cmath, csv, math, sys
row = next(r for r in csv.DictReader(open(sys.argv[1])) if float(r['freq']) == 0)
vb = 1.2 / 2.2 * cmath.exp(1j * math.pi / 6)
i = -cmath.exp(1j * math.pi / 6) / 2.2e3
got = complex(float(row['vr(b)']), float(row['vi(b)']))
assert abs(got - vb) < 1e-14 * abs(vb), (got, vb)
assert abs(float(row['ir(v1)']) - i.real) < 1e-14 * abs(i), (row['ir(v1)'], i)
EOP
cat > "$t/drv.cir" <<'EOD'
a driver from 0 Hz
V1 in 0 AC 1
R1 in a 8
YDRIVER d a 0 m 0 re=6 le=0.1m bl=5 mmd=10m cms=1m rms=1 a=0.01
YRADIATOR front m 0 a=0.01
.ac lin 3 0 200
.print ac vm(a)
.end
EOD
$MSSPICE run "$t/drv.cir" -o /dev/null 2> "$t/err"; [ $? -ne 0 ] || { echo "0 Hz driver ran"; exit 1; }
grep -q "drv.cir:4:9: error: driver 'd' has no finite value at 0 Hz: its impedance is singular at DC" "$t/err" || { cat "$t/err"; exit 1; }
cat > "$t/float.cir" <<'EOD'
a node held by a capacitor alone
V1 in 0 AC 1
C1 in a 1u
C2 a 0 1u
.ac lin 2 0 100
.print ac vm(a)
.end
EOD
$MSSPICE run "$t/float.cir" -o /dev/null 2> "$t/err"; [ $? -ne 0 ] || { echo "floating node at 0 Hz ran"; exit 1; }
grep -q "error: singular matrix at 0 Hz" "$t/err" || { cat "$t/err"; exit 1; }
for sw in "dec 1 1k 1k" "oct 3 1k 1k" "lin 5 1k 1k"; do
    sed "s/^\.ac .*/.ac $sw/" "$t/rlc.cir" > "$t/one.cir"
    $MSSPICE run "$t/one.cir" -o "$t/one.csv" || exit 1
    [ "$(sed 1d "$t/one.csv" | cut -d, -f1)" = "1.000000000e+03" ] || { echo ".ac $sw:"; cat "$t/one.csv"; exit 1; }
done
echo ok
