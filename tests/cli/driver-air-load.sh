#!/bin/sh
# YDRIVER mms= with a side loaded by a cavity and no radiator: the driver
# keeps that side's free-air load 8 rho a^3/3 (the closed box of
# netlists/closed-box.cir equals the same box with mmd = mms - 16 rho a^3/3
# and both air loads written out, the rear one as an acoustic mass
# 8 rho/(3 pi^2 a) in series with the box); a radiator on that side, or mmd=,
# adds nothing; a side on node 0 is a warning naming the fix.
set -u
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
deck=netlists/closed-box.cir
$MSSPICE run $deck --digits 16 -o "$t/auto.csv" 2> "$t/err" || { cat "$t/err"; exit 1; }
grep -q warning "$t/err" && { cat "$t/err"; exit 1; }
# explicit: mmd= (no air load handling) and both loads as elements
sed -e 's/mms=1.25998e-4/mmd={1.25998e-4 - 16*1.21*a^3\/3}/' \
    -e 's/^YCAVITY box r 0/Lair r bx {8*1.21\/(3*pi^2*a)}\nYCAVITY box bx 0/' $deck > "$t/explicit.cir"
grep -q '^Lair' "$t/explicit.cir" && grep -q 'mmd=' "$t/explicit.cir" || { echo "deck edit failed"; exit 1; }
$MSSPICE run "$t/explicit.cir" --digits 16 -o "$t/explicit.csv" || exit 1
$MSSPICE diff "$t/auto.csv" "$t/explicit.csv" --rtol 1e-12 || exit 1
# without the automatic load the two differ (the check can fail): the explicit deck without Lair
sed '/^Lair/d; s/YCAVITY box bx 0/YCAVITY box r 0/' "$t/explicit.cir" > "$t/short.cir"
$MSSPICE run "$t/short.cir" --digits 16 -o "$t/short.csv" || exit 1
if $MSSPICE diff "$t/auto.csv" "$t/short.csv" --rtol 1e-6 > /dev/null 2>&1; then echo "short deck should differ"; exit 1; fi
# rear on node 0 with mms=: the warning
sed 's/^YDRIVER d 1 0 f r /YDRIVER d 1 0 f 0 /; /^YCAVITY/d' $deck > "$t/open.cir"
$MSSPICE run "$t/open.cir" -o /dev/null 2> "$t/err" || exit 1
grep -q "warning: driver 'd': mms= includes a free-air load of 8 rho a^3/3 = 3.227e-06 kg on each side, but its rear side is node 0" "$t/err" ||
    { cat "$t/err"; exit 1; }
echo ok
