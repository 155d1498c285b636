#!/bin/sh
# A radiator on a box meshes at every box size, radius and place: centred (its
# rim's rightmost node on a grid line of a face with an even number of cells,
# as on the 0.2 and 0.24 m boxes at 4 kHz), on the face's axis and anywhere,
# at frequencies whose element sizes put the face's grid lines everywhere
# across it. Each run ends without an error; its radiation resistance is
# positive (the load is passive) and, on a front more than about two
# wavelengths wide (4 kHz), within 5 % of the same piston in an infinite
# baffle, R = rho c/(pi a^2) (1 - J1(2ka)/(ka)) (Kinsler et al., Fundamentals
# of Acoustics, 7.5; J1 by its series here): the box's edges move it by about
# 2.5 % at most in these placements, a patch of the wrong area or a hole in
# the mesh by far more.
set -e
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
n=0
for place in "0.2 0.0195 0 0" "0.2 0.0195 0.02 0" "0.2 0.03 -0.01 0.025" "0.24 0.0195 0 0" \
             "0.24 0.03 0 0" "0.24 0.0195 0.02 0" "0.16 0.0195 0 0" "0.25 0.03 0 0" "0.3 0.0195 0 0"; do
    set -- $place
    cat > "$t/d.cir" <<EOD
* a piston on a box
.options rho=1.21 c=343 validity=off
.model b enclosure (shape=box w=$1 h=$1 d=0.1)
I1 0 g AC 1
YRADIATOR pis g 0 a=$2 enclosure=b x=$3 y=$4
.ac list 2.5k 4k
.print ac vr(g)
.end
EOD
    $MSSPICE run "$t/d.cir" --no-cache -o "$t/out.csv" 2> "$t/err" || { echo "box $1 m, a=$2 at $3, $4:"; cat "$t/err"; exit 1; }
    awk -F, -v a="$2" -v what="box $1 m, a=$2 at $3, $4" '
        function j1(x,  s, u, m) { s = 0; u = x / 2; for (m = 0; m < 40; m++) { s += u; u *= -(x / 2) ^ 2 / ((m + 1) * (m + 2)) } return s }
        NR == 1 { next }
        { f = $1 + 0; r = $2 + 0; rows++
          if (!(r > 0)) { printf "%s: R = %s at %g Hz\n", what, $2, f; bad = 1 }
          if (f >= 4000) {
              k = 2 * atan2(0, -1) * f / 343
              ref = 1.21 * 343 / (atan2(0, -1) * a * a) * (1 - j1(2 * k * a) / (k * a))
              if (r / ref - 1 > 0.05 || r / ref - 1 < -0.05) { printf "%s: R = %g at %g Hz, baffled %g\n", what, r, f, ref; bad = 1 }
          } }
        END { if (rows != 2) { printf "%s: %d rows\n", what, rows; bad = 1 } exit bad }' "$t/out.csv"
    n=$((n + 1))
done
[ "$n" -eq 9 ]
