#!/bin/sh
# X ... m=N against the circuit written out: nested multipliers and an
# element's own m= compound (parallel copies of parallel copies), E keeps
# its voltage while G is multiplied, and K couples the divided inductors.
set -u
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
cat > "$t/m.cir" <<'EOD'
multiplied instances
V1 in 0 AC 1
R1 in a 1k
X1 a 0 outer m=2
R2 in b 1k
X2 b 0 relm m=3
R3 in c 1k
X3 c 0 ctl m=4
R4 in d 1k
X4 d 0 coupled m=2
.subckt outer p n
X1 p n rr m=3
.ends
.subckt rr p n
R1 p n 6k
C1 p n 10n
.ends
.subckt relm p n
R1 p n 6k m=2
C1 p n 10n
.ends
.subckt ctl p n
E1 q n p n 2
R1 q n 1k
G1 p n q n 1m
.ends
.subckt coupled p n
L1 p n 10m
L2 s n 10m
K1 L1 L2 0.9
R1 s n 50
.ends
.ac dec 2 100 10k
.print ac v(a) v(b) v(c) v(d)
.end
EOD
cat > "$t/plain.cir" <<'EOD'
the same, written out
V1 in 0 AC 1
R1 in a 1k
Ra a 0 1k
Ca a 0 60n
R2 in b 1k
Rb b 0 1k
Cb b 0 30n
R3 in c 1k
Ec q 0 c 0 2
Rq q 0 1k
Gc c 0 q 0 4m
R4 in d 1k
L1 d 0 5m
L2 s 0 5m
K1 L1 L2 0.9
Rs s 0 25
.ac dec 2 100 10k
.print ac v(a) v(b) v(c) v(d)
.end
EOD
$MSSPICE run "$t/m.cir" --digits 15 -o "$t/m.csv" 2> "$t/err" || { cat "$t/err"; exit 1; }
grep -q "m= of 'x1.x1' inside a subcircuit: msspice applies it" "$t/err" || { cat "$t/err"; exit 1; }
grep -q "m= of 'x2.r1' inside a subcircuit" "$t/err" || { cat "$t/err"; exit 1; }
grep -q "warning: 'x4.k1' couples inductors of a multiplied instance" "$t/err" || { cat "$t/err"; exit 1; }
$MSSPICE run "$t/plain.cir" --digits 15 -o "$t/p.csv" || exit 1
$MSSPICE diff "$t/m.csv" "$t/p.csv" --rtol 1e-12 --atol 1e-15 || exit 1
# an element that m= cannot multiply is an error
sed 's/^R1 q n 1k$/R1 q n 1k\nYCAVITY box q n v=1e-3/' "$t/m.cir" > "$t/bad.cir"
$MSSPICE run "$t/bad.cir" -o /dev/null 2> "$t/err"; [ $? -ne 0 ] || { echo "YCAVITY under m= ran"; exit 1; }
grep -q "error: the instance multiplier m= cannot multiply cavity 'x3.box'" "$t/err" || { cat "$t/err"; exit 1; }
echo ok
