#!/bin/sh
# LAPLACE forms beyond the golden deck 044: a control summed from several
# node voltages, a current control i(vx), powers of s (negative too), the
# G form, and the multiplier of an instance; each against H(j omega) by hand.
set -u
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
cat > "$t/lp.cir" <<'EOD'
laplace forms
.param tau=1m
V1 a 0 AC 1
V2 b 0 AC 1.5
R1 a 0 1k
R2 b 0 1k
E1 o1 0 LAPLACE {2*v(a)-v(b)} {1/(1+s*tau)**2}
Vs a s1 0
Rs s1 0 1k
E2 o2 0 LAPLACE {i(vs)} = {1000*(s*tau)/(1+s*tau)}
G3 0 o3 LAPLACE {v(a,b)} {1m/(s*tau)^-1}
R3 o3 0 1k
X4 a o4 lp m=3
R4 o4 0 1k
.subckt lp in out
G1 0 out LAPLACE {v(in)} {1m/(1+s*tau)}
.ends
.ac list 100 1k
.print ac vr(o1) vi(o1) vr(o2) vi(o2) vr(o3) vi(o3) vr(o4) vi(o4)
.end
EOD
$MSSPICE run "$t/lp.cir" --digits 15 -o "$t/out.csv" 2> "$t/err" && [ ! -s "$t/err" ] || { cat "$t/err"; exit 1; }
python3 - "$t/out.csv" <<'EOP' || exit 1
import csv, math, sys
for r in csv.DictReader(open(sys.argv[1])):
    s = 2j * math.pi * float(r['freq']) * 1e-3          # s tau
    want = {'o1': 0.5 / (1 + s) ** 2, 'o2': 1e-3 * 1000 * s / (1 + s),
            'o3': 1e-3 * s * (1 - 1.5) * 1e3, 'o4': 3 * 1e-3 / (1 + s) * 1e3}
    for n, w in want.items():
        got = complex(float(r['vr(%s)' % n]), float(r['vi(%s)' % n]))
        assert abs(got - w) <= 1e-13 * abs(w), (n, r['freq'], got, w)
EOP
echo ok
