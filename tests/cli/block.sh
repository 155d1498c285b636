#!/bin/sh
# A point's result does not depend on where the blocks of points start:
# MSSPICE_BLOCK=1, 7 and the default (32), on one and two threads, give the
# same bytes at --digits 17 (sweep and measures), on a stepped lumped deck
# with .meas lines, an FEA deck (modal and direct), a body's radiators (the
# sphere's series and a box by the BEM), a transmission line whose sweep
# re-pivots at a point inside a segment, and a sweep from 0 Hz.
set -eu
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
export MSSPICE_CACHE="$t/cache"
cat > "$t/body.cir" <<'EOD'
two caps on a sphere and a box by the BEM
.model ball enclosure (shape=sphere r=0.1)
.model cube enclosure (shape=box w=0.2 h=0.3 d=0.25)
I1 0 1 ac 1
YRADIATOR w 1 0 a=0.03 enclosure=ball
I2 0 2 ac 1
YRADIATOR t 2 0 a=0.01 enclosure=ball face=right
I3 0 3 ac 1
YRADIATOR b 3 0 a=0.05 enclosure=cube
.ac lin 12 100 1200
.print ac v(1) v(2) spl(w) spl(t, w) spl(b) di(b)
.meas ac wmax max spl(w)
.end
EOD
cat > "$t/dc.cir" <<'EOD'
a sweep from 0 Hz, a capacitor in series
V1 in 0 AC 1
C1 in a 1u
R1 a 0 1k
L1 a b 1m
R2 b 0 10
.ac lin 70 0 10k
.print ac v(a) v(b) i(v1)
.end
EOD
n=0
for deck in netlists/closed-box-step.cir tests/cli/oom/fea.cir "$t/body.cir" tests/golden/309-tline.cir "$t/dc.cir"; do
    OMP_NUM_THREADS=1 "$MSSPICE" run "$deck" --digits 17 -o "$t/ref.csv" --meas "$t/ref.meas" 2> /dev/null || true
    [ -s "$t/ref.csv" ] || { echo "FAIL: $deck: no output"; exit 1; }
    for b in 1 7 ""; do
        for j in 1 2; do
            rm -f "$t/o.csv" "$t/o.meas"
            MSSPICE_BLOCK=$b "$MSSPICE" run "$deck" -j $j --digits 17 -o "$t/o.csv" --meas "$t/o.meas" 2> /dev/null || true
            cmp -s "$t/o.csv" "$t/ref.csv" || { echo "FAIL: $deck: MSSPICE_BLOCK=$b -j $j: the sweep differs"; diff "$t/o.csv" "$t/ref.csv" | head -4; exit 1; }
            cmp -s "$t/o.meas" "$t/ref.meas" || { echo "FAIL: $deck: MSSPICE_BLOCK=$b -j $j: the measures differ"; exit 1; }
            n=$((n + 1))
        done
    done
done
# the transmission line does re-pivot
"$MSSPICE" run tests/golden/309-tline.cir --stats -o /dev/null 2>&1 | grep -q ', [1-9][0-9]* re-pivoted' || { echo "FAIL: 309 no longer re-pivots"; exit 1; }
echo "$n runs the same bytes"
echo pass
