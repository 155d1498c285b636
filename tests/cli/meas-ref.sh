#!/bin/sh
# ref(NAME) in a measure: measure NAME of the reference design (the deck's
# own values, run once): on the stepped closed box, a cost of eq. 63's form
# is zero for the variant that is the reference and equals the change
# relative to it, computed here from the measure table, for the others;
# in a deck without .step the reference is the run itself (cost 0); -D
# moves the reference; bad uses are errors.
set -eu
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
sed 's/^\.end$/.meas ac cost PARAM={-(fc - ref(fc))\/ref(fc)*0.6 + (qtc - ref(qtc))\/ref(qtc)*0.4}\n.end/' \
    netlists/closed-box-step.cir > "$t/cost.cir"
grep -q 'ref(fc)' "$t/cost.cir"
check() {   # $1: the reference vb
    python3 - "$t/m.csv" "$1" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
ref = [r for r in rows if float(r["vb"]) == float(sys.argv[2])]
assert ref, "no variant at the reference"
fc0, q0 = float(ref[0]["fc"]), float(ref[0]["qtc"])
for r in rows:
    want = -(float(r["fc"]) - fc0) / fc0 * 0.6 + (float(r["qtc"]) - q0) / q0 * 0.4
    got = float(r["cost"])
    assert abs(got - want) <= 1e-12 * max(1, abs(want)), (r["vb"], got, want)
    if float(r["vb"]) == float(sys.argv[2]):
        assert got == 0, got
print("costs against vb=%s: %s" % (sys.argv[2], [r["cost"] for r in rows]))
PY
}
$MSSPICE run "$t/cost.cir" --meas "$t/m.csv" -o /dev/null --digits 17
check 2e-6
$MSSPICE run "$t/cost.cir" -D vb=4u --meas "$t/m.csv" -o /dev/null --digits 17 2> /dev/null
check 4e-6
# ref() inside a .func that a measure calls
sed 's/^\.end$/.func cf(w) {(fc - ref(fc))\/ref(fc)*w}\n.meas ac cf5 PARAM={cf(0.5)}\n.end/' netlists/closed-box-step.cir > "$t/func.cir"
$MSSPICE run "$t/func.cir" --meas "$t/f.csv" -o /dev/null --digits 17 2> /dev/null
python3 - "$t/f.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
fc0 = [float(r["fc"]) for r in rows if float(r["vb"]) == 2e-6][0]
for r in rows:
    want = (float(r["fc"]) - fc0) / fc0 * 0.5
    assert abs(float(r["cf5"]) - want) <= 1e-12 * max(1, abs(want)), (r["vb"], r["cf5"], want)
assert any(float(r["cf5"]) != 0 for r in rows)
PY
# without .step: the run is its own reference
grep -v '^\.step' "$t/cost.cir" > "$t/one.cir"
$MSSPICE run "$t/one.cir" --meas "$t/one.csv" -o /dev/null
[ "$(tail -1 "$t/one.csv" | awk -F, '{print $NF}')" = "0.000000000e+00" ]
# errors
sed 's/ref(fc))\/ref(fc)/ref(fcc))\/ref(fc)/' "$t/cost.cir" > "$t/bad.cir"
st=0; $MSSPICE run "$t/bad.cir" -o /dev/null 2> "$t/err" || st=$?
grep -q "undefined parameter 'fcc' (not a measure, not a top-level .param)" "$t/err" && [ $st -eq 2 ] || { cat "$t/err"; exit 1; }
echo pass
