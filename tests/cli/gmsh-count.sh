#!/bin/sh
# The mode count of msspice modes ("N modes below F Hz", the inertia of
# K - w^2 M that sizes a sweep's modal basis) on two Gmsh meshes, against
# independent counts: the modes msspice's ARPACK run lists below F, and the
# eigenfrequencies below F of CalculiX's *FREQUENCY step (N + 20 modes) on
# the mesh exported by `msspice modes --inp`. The first 10 eigenfrequencies
# of both are compared too. Fails if a count differs.
#
# The meshes are coarse versions of bench/fea/cap.msh and disc.msh (made by
# `gmsh -2 bench/fea/cap.geo -clscale 2 -o tests/cli/gmsh-count/cap.msh`,
# disc likewise): a 10 mm cap of 1 mm sag and a flat 10 mm disc, 0.1 mm PEI
# film, clamped rim. CalculiX expands each shell into a layer of bricks,
# which on these coarse meshes is stiffer than msspice's shell: up to 3 % on
# the cap and 4 % on the flat disc (msspice's first disc mode is within
# 0.2 % of the clamped Kirchhoff plate's, 817 Hz). A count is only decisive
# where no eigenfrequency of either program lies near the cut, so each
# mesh's cut (modesfactor x ftop, via ftop=) sits in a gap of the spectrum,
# and the test also fails if a mode of either comes within 3 % of it. On the
# finer bench meshes the default 40 kHz cut is compared (bench/fea/gmsh.sh).
set -eu
MSSPICE=${MSSPICE:-build/msspice}
if ! command -v ccx > /dev/null 2>&1; then
    echo "skip: ccx (CalculiX, Debian package calculix-ccx) is not installed"
    exit 0
fi
here=$(cd "$(dirname "$0")" && pwd)
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
export MSSPICE_CACHE="$t/cache"

# $1 = mesh, $2 = ftop (the cut is 2 x ftop), $3 = tolerance on the first 10 modes, %
check() {
    cp "$here/gmsh-count/$1.msh" "$t/"
    printf '%s\n.model %s shell63 (mesh=%s.msh e=3.35g nu=0.36 rho=1270 t=0.1m fix=rim:123456 drive=film radiate=film ftop=%s)\n.end\n' \
        "$1" "$1" "$1" "$2" > "$t/$1.cir"
    $MSSPICE modes "$t/$1.cir" -n 1 -o /dev/null 2> "$t/$1.err"
    n=$(sed -n 's/.*; \([0-9]*\) modes below \([0-9.e+]*\) Hz .*/\1/p' "$t/$1.err")
    cut=$(sed -n 's/.*; \([0-9]*\) modes below \([0-9.e+]*\) Hz .*/\2/p' "$t/$1.err")
    [ -n "$n" ] && [ -n "$cut" ] || { echo "FAIL: $1: no mode count in msspice's note"; cat "$t/$1.err"; exit 1; }
    $MSSPICE modes "$t/$1.cir" -n $((n + 20)) --inp "$t/$1.inp" -o "$t/$1.csv" 2> /dev/null
    tail -n +2 "$t/$1.csv" | cut -d, -f2 | sort -g > "$t/$1.ms"
    (cd "$t" && ccx -i "$1" > "$1.log" 2>&1) || { echo "FAIL: ccx -i $1 exited non-zero"; tail -20 "$t/$1.log"; exit 1; }
    if grep -q '\*ERROR' "$t/$1.log"; then echo "FAIL: ccx $1:"; grep -A3 '\*ERROR' "$t/$1.log"; exit 1; fi
    awk '/E I G E N V A L U E   O U T P U T/ { on = 1; next }
         on && /P A R T I C I P A T I O N/ { exit }
         on && NF == 5 && $1 ~ /^[0-9]+$/ { print $4 + 0 }' "$t/$1.dat" | sort -g > "$t/$1.ccx"
    [ "$(wc -l < "$t/$1.ccx")" -eq $((n + 20)) ] || { echo "FAIL: $1: ccx listed $(wc -l < "$t/$1.ccx") of $((n + 20)) modes"; exit 1; }
    arpack=$(awk -v f="$cut" '$1 < f' "$t/$1.ms" | wc -l)
    calculix=$(awk -v f="$cut" '$1 < f' "$t/$1.ccx" | wc -l)
    echo "$1 ($(sed -n 's/.*: \([0-9]* nodes, [0-9]* elements\).*/\1/p' "$t/$1.err")): below $cut Hz msspice counts $n, its ARPACK lists $arpack, CalculiX $calculix"
    [ "$n" -eq "$arpack" ] && [ "$n" -eq "$calculix" ] || { echo "FAIL: $1: the counts differ"; exit 1; }
    cat "$t/$1.ms" "$t/$1.ccx" | awk -v f="$cut" '{ d = $1 / f - 1; if (d < 0) d = -d; if (d < 0.03) { print "FAIL: a mode at " $1 " Hz, within 3 % of the cut " f " Hz: the count is not decisive"; exit 1 } }'
    paste -d' ' "$t/$1.ms" "$t/$1.ccx" | head -10 | awk -v tol="$3" '
        { d = 100 * ($1 - $2) / $2; a = d < 0 ? -d : d; if (a > worst) worst = a
          printf "  mode %2d  msspice %9.2f Hz  ccx %9.2f Hz  %+6.2f %%\n", NR, $1, $2, d }
        END { if (worst > tol) { printf "FAIL: the first 10 modes differ by up to %.2f %% > %g %%\n", worst, tol; exit 1 } }'
}
check cap 5k 1.5     # cut 10 kHz: 17 modes, between 9.4 and 10.4 kHz
check disc 3.2k 5    # cut 6.4 kHz: 12 modes, between 5.6 and 6.9 kHz
echo pass
