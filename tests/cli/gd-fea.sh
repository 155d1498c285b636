#!/bin/sh
# gd() of a deck with an FEA diaphragm (the two-port YZFEA2, and the
# one-port YZFEA in its place): its mobility is a table of the sweep's
# points with no frequency derivative, so the group delay comes from
# neighbouring points, with a warning that says so (once, whatever the
# variants); without the FEA element the same deck's delay is exact (no
# warning).
set -eu
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
export MSSPICE_CACHE="$t/cache"
cat > "$t/fea.cir" <<'EOD'
coarse FEA speaker, its group delay
.options validity=off
.param re=7.76
.model dia shell63 (ncorr=0 nsec=2 ndome=2 nroll=4 ncoil=2 ncirc=16)
V1 1 0 AC 2
Re 1 2 {re}
YGYRATOR bl 2 0 m1 0 r=0.54
YZFEA2 zms m1 0 m2 0 model=dia
YTRANSFORMER sd m2 0 f 0 n={area(dia)}
YRADIATOR rad f 0 a=6.2m
.ac dec 10 200 5k
.print ac gd(spl(rad))
.step param re list 7 8
.end
EOD
sed 's/^YZFEA2 zms m1 0 m2 0 model=dia$/YZFEA zms m1 m2 model=dia/' "$t/fea.cir" > "$t/oneport.cir"
for k in "fea:FEA two-port diaphragm" "oneport:FEA one-port impedance"; do
    $MSSPICE run "$t/${k%%:*}.cir" -o "$t/out.csv" 2> "$t/err"
    [ "$(grep -c "warning: ${k#*:} 'zms' gives no frequency derivative (its values are a table of the sweep's points): the group delays gd() of this deck come from neighbouring points of the sweep and depend on its spacing, not exact" "$t/err")" -eq 1 ] ||
        { cat "$t/err"; exit 1; }
    python3 -c "
import csv, math, sys
rows = list(csv.DictReader(open('$t/out.csv')))
assert rows and all(math.isfinite(float(r['gd(spl(rad))'])) for r in rows), rows[:3]"
done
sed 's/^YZFEA2 zms m1 0 m2 0 model=dia$/Lm m1 m2 0.1m\nCm m2 m3 1m\nRm m3 m4 0.1/; s/^YTRANSFORMER sd m2 0/YTRANSFORMER sd m4 0/' "$t/fea.cir" > "$t/lumped.cir"
$MSSPICE run "$t/lumped.cir" -o /dev/null 2> "$t/err"
! grep -q "frequency derivative" "$t/err" || { cat "$t/err"; exit 1; }
echo pass
