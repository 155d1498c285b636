# LAPACK, BLAS, ARPACK, MUMPS and CHOLMOD are not linked into the program:
# it opens msspice-numeric.so from beside itself on the first solve that
# needs them (a BEM here). Without it every other deck runs, and such a
# solve is an error saying where it looked (status 2); MSSPICE_NUMERIC names
# it elsewhere and gives the same bytes.
set -eu
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
dir=$(cd "$(dirname "$MSSPICE")" && pwd)
[ -f "$dir/msspice-numeric.so" ] || { echo "FAIL: no msspice-numeric.so beside $MSSPICE"; exit 1; }
# the program's start loads none of them
if ldd "$MSSPICE" | grep -E 'lib(lapack|blas|openblas|arpack|[dz]mumps|cholmod|gfortran)'; then
    echo "FAIL: $MSSPICE links the numerical libraries it should open"; exit 1
fi
cat > "$t/bem.cir" <<'CIR'
* a box at one frequency: its BEM factors through LAPACK
.model cab enclosure (shape=box w=0.2 h=0.35 d=0.29)
V1 in 0 AC 1
R1 in a 10
YRADIATOR woofer a 0 a=80m enclosure=cab
.ac list 100
.print ac spl(woofer, r=2)
.end
CIR
$MSSPICE run "$t/bem.cir" --no-cache -o "$t/ref.csv"
[ "$(wc -l < "$t/ref.csv")" -eq 2 ]
mkdir "$t/alone"
cp "$MSSPICE" "$t/alone/msspice"
"$t/alone/msspice" run netlists/rlc-bandpass.cir -o /dev/null
st=0; "$t/alone/msspice" run "$t/bem.cir" --no-cache -o "$t/no.csv" 2> "$t/err" || st=$?
[ $st -eq 2 ] && grep -q "^msspice: error: msspice-numeric.so is not installed: looked for it in $t/alone, $t/alone/.., $t/alone/../lib/msspice and $t/alone/msspice (MSSPICE_NUMERIC names another path)\$" "$t/err" ||
    { echo "FAIL: a BEM without msspice-numeric.so: exit $st"; cat "$t/err"; exit 1; }
st=0; MSSPICE_NUMERIC="$t/none.so" $MSSPICE run "$t/bem.cir" --no-cache -o /dev/null 2> "$t/err" || st=$?
[ $st -eq 2 ] && grep -q "^msspice: error: $t/none.so (MSSPICE_NUMERIC) does not exist\$" "$t/err" ||
    { echo "FAIL: MSSPICE_NUMERIC naming nothing: exit $st"; cat "$t/err"; exit 1; }
echo 'not an object' > "$t/bad.so"
st=0; MSSPICE_NUMERIC="$t/bad.so" $MSSPICE run "$t/bem.cir" --no-cache -o /dev/null 2> "$t/err" || st=$?
[ $st -eq 2 ] && grep -q "^msspice: error: $t/bad.so: " "$t/err" ||
    { echo "FAIL: MSSPICE_NUMERIC naming a file that is no shared object: exit $st"; cat "$t/err"; exit 1; }
MSSPICE_NUMERIC="$dir/msspice-numeric.so" "$t/alone/msspice" run "$t/bem.cir" --no-cache -o "$t/env.csv"
cmp "$t/ref.csv" "$t/env.csv" || { echo "FAIL: the BEM through MSSPICE_NUMERIC differs"; exit 1; }
echo pass
