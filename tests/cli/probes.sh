#!/bin/sh
# i() of the elements without a branch of their own (C, I, G, F, R) equals
# its definition evaluated from the printed node voltages and the
# controlling source's current: the probes that no golden deck reaches
# (ngspice prints only the currents of voltage sources).
set -eu
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
cat > "$t/p.cir" <<'EOD'
probes
V1 in 0 AC 1 20
R1 in a 1k
C1 a b 100n
R2 b 0 2k
I1 0 b AC 1m 45
Vs a s 0
Rs s 0 3k
G1 0 g a b 2m
Rg g 0 500
F1 0 f Vs 1.5
Rf f 0 700
.ac list 100 1k 10k
.print ac v(a) v(b) i(vs) i(c1) i(i1) i(g1) i(f1) i(r2)
.end
EOD
$MSSPICE run "$t/p.cir" --digits 15 -o "$t/out.csv" 2> "$t/err" && [ ! -s "$t/err" ] || { cat "$t/err"; exit 1; }
python3 - "$t/out.csv" <<'EOP'
import cmath, csv, math, sys
for r in csv.DictReader(open(sys.argv[1])):
    w = 2 * math.pi * float(r['freq'])
    c = lambda n: complex(float(r[n[0] + 'r' + n[1:]]), float(r[n[0] + 'i' + n[1:]]))
    va, vb, ivs = c('v(a)'), c('v(b)'), c('i(vs)')
    want = {'i(c1)': 1j * w * 100e-9 * (va - vb), 'i(i1)': 1e-3 * cmath.exp(1j * math.pi / 4),
            'i(g1)': 2e-3 * (va - vb), 'i(f1)': 1.5 * ivs, 'i(r2)': vb / 2e3}
    for n, x in want.items():
        got = c(n)
        assert abs(got - x) <= 1e-12 * abs(x), (n, r['freq'], got, x)
print("pass")
EOP
