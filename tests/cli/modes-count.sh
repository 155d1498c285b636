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
echo pass
