#!/bin/sh
# spl() sums the volume velocity of any number of radiators: ten equal
# ones, each driven alike, give the pressure of one times ten (+20 dB), to
# rounding (the list had a limit of 8, and a 9th gave a parse error).
set -u
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
{ echo "ten radiators"; echo "V1 1 0 AC 1"
  for i in $(seq 1 10); do echo "Rs$i 1 a$i 1"; echo "YRADIATOR r$i a$i 0 a=10m"; done
  echo ".ac dec 5 100 10k"
  echo ".print ac spl(r1) spl(r1,r2,r3,r4,r5,r6,r7,r8,r9,r10)"; echo ".end"; } > "$t/ten.cir"
$MSSPICE run "$t/ten.cir" --digits 16 -o "$t/ten.csv" || exit 1
python3 - "$t/ten.csv" <<'PY' || exit 1
import csv, math, sys
rows = list(csv.reader(open(sys.argv[1])))[1:]
assert len(rows) == 11, rows
for r in rows:
    one, ten = float(r[1]), float(r[2])
    if abs(ten - one - 20 * math.log10(10)) > 1e-9:
        sys.exit("f %s: spl of ten %.12f, of one %.12f: not +20 dB" % (r[0], ten, one))
print("ten radiators: +20 dB at every point")
PY
echo ok
