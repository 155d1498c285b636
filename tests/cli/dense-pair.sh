#!/bin/sh
# Dense points two at a time (core/dense.h's pair, the default) give the
# bytes of the one-point path (MSSPICE_DENSE=single) at --digits 17, the
# same diagnostics and the same counts of factorizations, refactorizations
# and re-pivoted points: a transmission line whose sweep re-pivots at the
# second point of a pair (its own sweep) and at the first (a sweep shifted
# by a point), group delays (each point's derivative solved with its own
# lane's factors), a sweep from 0 Hz, a stepped deck with .meas lines; each
# at 1 and 2 threads and with blocks of 3 and 7 points (blocks that start
# inside a segment, pairs cut by a block's end).
set -eu
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
sed 's/^\.ac .*/.ac lin 8 100meg 450meg/' tests/golden/309-tline.cir > "$t/tline-shift.cir"
cat > "$t/gd.cir" <<'EOD'
group delays of a two-pole filter and a closed box
V1 in 0 AC 1
R1 in a 8
L1 a b 1m
C1 b 0 20u
R2 b 0 6
.subckt box e vb=2e-3
YDRIVER spk e 0 f b re=6.2 le=0.4m bl=6 mmd=12m cms=0.9m rms=1.1 a=0.0133
YRADIATOR front f 0 a=0.0133
YCAVITY cab b 0 v={vb}
.ends box
V2 d 0 AC 2.83
X1 d box vb=3e-3
.ac dec 40 10 20k
.print ac gd(v(b)) vp(b) gd(spl(x1.front, r=1)) zm(v2)
.end
EOD
cat > "$t/dc.cir" <<'EOD'
a sweep from 0 Hz into a series capacitor, a coil and a shunt tank
I1 0 in AC 1m
RS in 0 50
CB in m 4.7u
LS m o 220u
RL o 0 8
LT o t 1.5m
CT t 0 10u
.ac lin 41 0 20k
.print ac vm(o) vp(o) vm(t) vm(m)
.end
EOD
stats() { sed -n 's/^msspice: \([0-9]* variants.*re-pivoted\).*/\1/p' "$1"; }
n=0
for deck in tests/golden/309-tline.cir "$t/tline-shift.cir" "$t/gd.cir" "$t/dc.cir" netlists/closed-box-step.cir; do
    for b in "" 3 7; do
        for j in 1 2; do
            for m in single pair; do
                st=0
                if [ $m = single ]; then
                    MSSPICE_DENSE=single MSSPICE_BLOCK=$b "$MSSPICE" run "$deck" -j $j --digits 17 --stats \
                        -o "$t/$m.csv" --meas "$t/$m.meas" 2> "$t/$m.err" || st=$?
                else
                    MSSPICE_BLOCK=$b "$MSSPICE" run "$deck" -j $j --digits 17 --stats \
                        -o "$t/$m.csv" --meas "$t/$m.meas" 2> "$t/$m.err" || st=$?
                fi
                echo "$st" > "$t/$m.st"
                grep -v '^msspice: ' "$t/$m.err" > "$t/$m.diag" || true
            done
            what="$deck, MSSPICE_BLOCK=$b -j $j"
            [ -s "$t/single.csv" ] || { echo "FAIL: $what: no output"; exit 1; }
            cmp -s "$t/single.st" "$t/pair.st" || { echo "FAIL: $what: exit status $(cat "$t/single.st") one at a time, $(cat "$t/pair.st") in pairs"; exit 1; }
            cmp -s "$t/single.csv" "$t/pair.csv" || { echo "FAIL: $what: the sweep differs"; diff "$t/single.csv" "$t/pair.csv" | head -4; exit 1; }
            cmp -s "$t/single.meas" "$t/pair.meas" || { echo "FAIL: $what: the measures differ"; exit 1; }
            cmp -s "$t/single.diag" "$t/pair.diag" || { echo "FAIL: $what: the diagnostics differ"; diff "$t/single.diag" "$t/pair.diag" | head -4; exit 1; }
            [ "$(stats "$t/single.err")" = "$(stats "$t/pair.err")" ] ||
                { echo "FAIL: $what: statistics '$(stats "$t/single.err")' one at a time, '$(stats "$t/pair.err")' in pairs"; exit 1; }
            n=$((n + 1))
        done
    done
done
# the transmission line re-pivots in both sweeps; the group delays are there
for deck in tests/golden/309-tline.cir "$t/tline-shift.cir"; do
    "$MSSPICE" run "$deck" --stats -o /dev/null 2>&1 | grep -q ', [1-9][0-9]* re-pivoted' || { echo "FAIL: $deck no longer re-pivots"; exit 1; }
done
head -n 1 "$t/pair.csv" > /dev/null
"$MSSPICE" run "$t/gd.cir" -o "$t/gd.csv" 2> /dev/null
head -n 1 "$t/gd.csv" | grep -q 'gd' || { echo "FAIL: gd.cir prints no group delay"; exit 1; }
echo "$n runs the same bytes one point at a time and in pairs"
echo pass
