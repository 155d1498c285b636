#!/bin/sh
# Every golden deck through MUMPS (.options acsolver=mumps after its title)
# against its ngspice or closed-form reference, at the tolerances the
# golden suite uses: both of MUMPS's routes across every element type, and
# a 2-unknown deck that PORD cannot order (AMD there).
set -eu
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d)
m=tests/golden/.acsolver-$$.cir   # in the decks' directory: their .include paths are relative to it
trap 'rm -rf "$t" "$m"' EXIT
n=0
for deck in tests/golden/*.cir; do
    ref=${deck%.cir}.ref.csv
    shared=$(sed -n 's/^\* reference: *//p' "$deck")
    [ -n "$shared" ] && ref=tests/golden/$shared
    [ -f "$ref" ] || continue
    { head -n 1 "$deck"; echo ".options acsolver=mumps"; tail -n +2 "$deck"; } > "$m"
    st=0
    "$MSSPICE" run "$m" --digits 16 -o "$t/out.csv" --stats 2> "$t/err" || st=$?
    rm -f "$m"
    [ $st -eq 0 ] || { echo "FAIL $deck: exit $st"; cat "$t/err"; exit 1; }
    grep -q '^msspice: MUMPS factored' "$t/err" || { echo "FAIL $deck: not through MUMPS"; exit 1; }
    "$MSSPICE" diff "$t/out.csv" "$ref" --rtol 1e-9 --atol 1e-15 > "$t/diff" 2>&1 ||
        { echo "FAIL $deck"; cat "$t/diff"; exit 1; }
    n=$((n + 1))
done
[ $n -ge 90 ] || { echo "FAIL only $n golden decks"; exit 1; }
echo pass
