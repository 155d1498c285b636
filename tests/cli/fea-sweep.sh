#!/bin/sh
# The FEA impedance at a frequency does not depend on the other frequencies
# of the sweep: for every damping option (the default bands, zeta=, eta=,
# alpha=/beta=) and both methods, Z at 20 Hz, 400 Hz and 1 kHz is the same
# to the last digit swept alone and with 5, 12 and 20 kHz added (the modal
# basis covers modesfactor x ftop, 40 kHz, for any sweep within ftop; it
# followed the sweep's top frequency, so adding 20 kHz changed Z at 20 Hz:
# this test fails on that build at its first case).
# Where both methods apply the same damping (structural: the bands as
# K(1 + 2j zeta); hysteretic: K(1 + j eta); Rayleigh: C = alpha M + beta K),
# the modal and the direct method agree within 0.5 % in |Z| over 400
# points from 20 Hz to 20 kHz (Rayleigh missed by 1.6 % while its residual
# was undamped). And the residual of the left-out modes is damped as the
# kept modes are: six modes and the residual give the full basis's Z within
# 0.3 % in its real part (the loss) from 20 Hz to 2 kHz, for every option
# (the viscous bands missed by 2.8 % at 20 Hz with a residual damped as a
# complex stiffness, Rayleigh by 1 % with an undamped one).
set -eu
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
export MSSPICE_CACHE="$t/cache"
mesh="ncorr=0 nsec=4 ndome=2 nroll=4 ncoil=2 ncirc=32"
for damp in "" "zeta=0.05" "damping=structural" "eta=0.05" "alpha=50 beta=2e-6"; do
    for method in modal direct; do
        for which in alone with; do
            sweep="20 400 1k"
            [ $which = alone ] || sweep="$sweep 5k 12k 20k"
            printf 'sweep\n.model dia shell63 (%s %s method=%s)\nV1 1 0 AC 1\nYZFEA z 1 0 model=dia\n.ac list %s\n.print ac zr(v1) zi(v1)\n.end\n' \
                "$mesh" "$damp" "$method" "$sweep" > "$t/d.cir"
            $MSSPICE run "$t/d.cir" --digits 17 --no-cache -o "$t/out.csv"
            head -4 "$t/out.csv" > "$t/$which.csv"
        done
        cmp -s "$t/alone.csv" "$t/with.csv" || { echo "FAIL: damping '$damp', $method: Z depends on the sweep"; diff "$t/alone.csv" "$t/with.csv"; exit 1; }
    done
done
echo "Z at 20, 400, 1k Hz independent of the sweep: 5 damping options x 2 methods"
two() {   # two() NAME "KEYS OF A" "KEYS OF B" SWEEP: Z of the two models
    printf '%s\n.model da shell63 (%s %s)\n.model db shell63 (%s %s)\nV1 1 0 AC 1\nYZFEA z1 1 0 model=da\nV2 2 0 AC 1\nYZFEA z2 2 0 model=db\n.ac %s\n.print ac zr(v1) zi(v1) zr(v2) zi(v2)\n.end\n' \
        "$1" "$mesh" "$2" "$mesh" "$3" "$4" > "$t/two.cir"
    $MSSPICE run "$t/two.cir" --no-cache -o "$t/$1.csv"
}
for damp in "damping=structural" "eta=0.05" "alpha=50 beta=2e-6"; do
    two md "$damp" "$damp method=direct" "dec 133 20 20k"
    python3 - "$t/md.csv" "$damp" <<'EOP'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
z = lambda r, k: abs(complex(float(r['zr(v%d)' % k]), float(r['zi(v%d)' % k])))
worst = max((abs(z(r, 1) / z(r, 2) - 1), float(r['freq'])) for r in rows)
assert len(rows) == 400 and worst[0] <= 5e-3, (sys.argv[2], worst)
print("%s: modal and direct within %.2g %% in |Z| (worst at %.5g Hz), 400 points" % (sys.argv[2], 100 * worst[0], worst[1]))
EOP
done
for damp in "" "damping=structural" "eta=0.05" "alpha=50 beta=2e-6"; do
    two res "$damp" "$damp nmodes=6" "dec 50 20 2k"
    python3 - "$t/res.csv" "${damp:-default bands}" <<'EOP'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
worst = max((abs(float(r['zr(v2)']) / float(r['zr(v1)']) - 1), float(r['freq'])) for r in rows)
assert len(rows) == 101 and worst[0] <= 3e-3, (sys.argv[2], worst)
print("%s: 6 modes + residual give the full basis's Re Z within %.2g %% (worst at %.5g Hz)" % (sys.argv[2], 100 * worst[0], worst[1]))
EOP
done
echo pass
