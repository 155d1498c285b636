#!/bin/sh
# msspice modes reports how many modes lie below the default modal basis's
# cut (modesfactor x ftop, 40 kHz), counted by the inertia of K - w^2 M;
# the count equals the modes that ARPACK lists below 40 kHz when asked for
# more, on the default microspeaker and on a shallower dome. Modes need
# no drive: a Gmsh mesh without the default groups (drive, diaphragm)
# gives its modes and says it has no radiating set; a group the card names
# and the mesh lacks is still an error.
set -eu
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
printf 'modes\n.model dia shell63 (ncorr=0)\n.end\n' > "$t/a.cir"
printf 'modes\n.model dia shell63 (ncorr=0 hdome=0.3m nsec=6)\n.end\n' > "$t/b.cir"
for d in a b; do
    $MSSPICE modes "$t/$d.cir" -n 140 -o "$t/$d.csv" 2> "$t/err"
    said=$(sed -n 's/.*; \([0-9]*\) modes below 40000 Hz (modesfactor x ftop: the modal basis of a sweep within ftop)$/\1/p' "$t/err")
    listed=$(awk -F, 'NR > 1 && $2 < 40000' "$t/$d.csv" | wc -l)
    top=$(tail -1 "$t/$d.csv" | cut -d, -f2)
    awk -v top="$top" 'BEGIN { exit !(top > 40000) }' || { echo "FAIL: 140 modes reach only $top Hz"; exit 1; }
    [ -n "$said" ] && [ "$said" -eq "$listed" ] || { echo "FAIL: $d: the note says '$said', ARPACK lists $listed below 40 kHz"; cat "$t/err"; exit 1; }
    echo "$d: $said modes below 40 kHz, as listed"
done
cp tests/cli/gmsh-count/disc.msh "$t/"
printf 'modes\n.model g shell63 (mesh=disc.msh e=3.35g nu=0.36 rho=1270 t=0.1m fix=rim:123456)\n.end\n' > "$t/g.cir"
$MSSPICE modes "$t/g.cir" -n 3 -o "$t/g.csv" 2> "$t/err" || { echo "FAIL: modes of a mesh without drive groups"; cat "$t/err"; exit 1; }
grep -q "free DOF, no radiating set, mass" "$t/err" && [ "$(wc -l < "$t/g.csv")" -eq 4 ] || { cat "$t/err" "$t/g.csv"; exit 1; }
printf 'modes\n.model g shell63 (mesh=disc.msh e=3.35g nu=0.36 rho=1270 t=0.1m fix=rim:123456 drive=ring)\n.end\n' > "$t/h.cir"
st=0; $MSSPICE modes "$t/h.cir" -n 3 -o "$t/h.csv" 2> "$t/err" || st=$?
[ $st -eq 2 ] && grep -q "error: model 'g': no group 'ring' for drive= in the mesh (groups: rim, film)" "$t/err" ||
    { echo "FAIL: a named drive group the mesh lacks: exit $st"; cat "$t/err"; exit 1; }
echo "a mesh without drive groups: its modes; a named group it lacks: an error"
# -n beyond the model: a small plate (4 x 4 quads, 54 free DOF, 9 of them
# drilling rotations without mass) has 45 modes; asking for 500 lists all of
# them (the dense eigensolver, not ARPACK's failure) and says so; they are
# the modes ARPACK finds where it can (a 12 x 12 plate: the first five
# alike to 9 digits, dense against ARPACK)
printf 'sq\n.model p shell63 (geometry=rect lx=20m ly=20m nx=4 ny=4 e=3.35g nu=0.36 rho=1270 t=50u)\n.end\n' > "$t/s.cir"
$MSSPICE modes "$t/s.cir" -n 500 -o "$t/s.csv" 2> "$t/err" || { echo "FAIL: -n 500 on a small model"; cat "$t/err"; exit 1; }
[ "$(wc -l < "$t/s.csv")" -eq 46 ] || { echo "FAIL: $(($(wc -l < "$t/s.csv") - 1)) modes, not 45"; exit 1; }
grep -q "note: model 'p' has 45 modes (its 54 free DOF less the drilling rotations, which carry no mass): all of them are printed" "$t/err" ||
    { cat "$t/err"; exit 1; }
printf 'sq\n.model p shell63 (geometry=rect lx=20m ly=20m nx=12 ny=12 e=3.35g nu=0.36 rho=1270 t=50u)\n.end\n' > "$t/q.cir"
$MSSPICE modes "$t/q.cir" -n 5 -o "$t/arpack.csv" 2> /dev/null
$MSSPICE modes "$t/q.cir" -n 300 -o "$t/dense.csv" 2> /dev/null
python3 - "$t/arpack.csv" "$t/dense.csv" <<'PY'
import sys
a = [float(l.split(",")[1]) for l in open(sys.argv[1]).read().split("\n")[1:] if l]
d = [float(l.split(",")[1]) for l in open(sys.argv[2]).read().split("\n")[1:] if l]
assert all(abs(x / y - 1) < 1e-9 for x, y in zip(a, d[:5])), (a, d[:5])
print("dense and ARPACK agree on the first five modes")
PY
echo pass
