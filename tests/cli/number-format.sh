#!/bin/sh
# The tables' numbers are printf's "%.*e" made without printf: the same
# stepped runs written by the fast formatter and with MSSPICE_FMT=printf
# (snprintf, and the rows one number at a time) are the same bytes, at
# every digit count. The small deck's steps take numbers to every path of
# the formatter (a subnormal, 1e-30, 1e300, zeros, -inf in vdb of a zero);
# the stepped microspeaker is the benchmark's run.
set -eu
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
cat > "$t/n.cir" <<'EOD'
number formats
.param rv=1k g=1
V1 1 0 AC 1
R1 1 2 {rv}
R2 2 0 1k
E1 3 0 2 0 {g}
R3 3 0 1
.ac dec 7 1 1meg
.step param rv list 1e-30 0.5 1k 3.3e30
.step param g list 0 -1e-300 2.5e-310 -2.5 1e300
.print ac vr(2) vi(2) vm(3) vp(3) vdb(3) vr(3) vi(3) ir(V1) ii(V1)
.meas ac v3 FIND vm(3) AT=1k
.meas ac d3 FIND vdb(3) AT=1k
.end
EOD
same() {   # $1 deck, $2 digits
    $MSSPICE run "$1" --digits "$2" -o "$t/fast.csv" --meas "$t/fast-meas.csv" 2> "$t/err" || { cat "$t/err"; exit 1; }
    MSSPICE_FMT=printf $MSSPICE run "$1" --digits "$2" -o "$t/printf.csv" --meas "$t/printf-meas.csv" 2> "$t/err" ||
        { cat "$t/err"; exit 1; }
    cmp "$t/fast.csv" "$t/printf.csv" || { echo "$1 at $2 digits: the tables differ"; exit 1; }
    cmp "$t/fast-meas.csv" "$t/printf-meas.csv" || { echo "$1 at $2 digits: the measures differ"; exit 1; }
}
for d in 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17; do same "$t/n.cir" $d; done
# the deck reaches what it is meant to (17 digits): -inf, a subnormal, 1e300, no "-0"
grep -q ',-inf,' "$t/fast.csv" && grep -q '^1.0000000000000001e-30,2.5000000000000171e-310,' "$t/fast.csv" &&
    grep -q ',1.0000000000000001e+300,' "$t/fast.csv" && ! grep -q -- '-0\.0*e+00' "$t/fast.csv" ||
    { echo "the deck's table lacks a case it is meant to hold"; head -3 "$t/fast.csv"; exit 1; }
for d in 6 16; do same bench/step/vented-step.cir $d; done
echo "17 digit counts x 20 variants, and the 1,000 stepped variants at 6 and 16 digits: the same bytes as snprintf's"
