#!/bin/sh
# An enclosure's cache entry keeps the meshes its solutions are on, so that a
# hit builds none: the hit's output is the uncached run's byte for byte at 17
# digits, on the axis, off it, behind the box, close to its front (where the
# field integrals take their finer rule), in lw(), swl() and di(); one
# radiator's field asked for alone or beside the others' at the same point
# gives the same bytes; a stepped polar family solves the body once; an entry whose kept mesh names a node it does not
# have (a valid checksum around it) is damaged: computed again, the same
# bytes, replaced.
set -e
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
export MSSPICE_CACHE="$t/cache"
deck="$t/box.cir"
cat > "$deck" <<'EOD'
* two mouths on a coarse box
.model cab enclosure (shape=box w=0.2 h=0.3 d=0.25)
V1 a 0 AC 1
R1 a b 10
YRADIATOR w b 0 a=50m enclosure=cab y=-0.03
R2 a c 20
YRADIATOR t c 0 a=15m enclosure=cab y=0.08
.ac list 100 450 900
.print ac spl(w, t, r=2) spl(w, r=2) spl(t, r=2, angle=40, phi=90) spl(w, t, r=1.5, angle=150)
+ spl(w, t, r=0.04) lw(w, t, r=2) swl(w, t) di(w, t) di(w, t, angle=60)
.end
EOD
$MSSPICE run "$deck" --no-cache --digits 17 -o "$t/ref.csv"
$MSSPICE run "$deck" --digits 17 -o "$t/a.csv" --stats 2> "$t/err"
grep -q ' 1 enclosure solves;' "$t/err" || { cat "$t/err"; exit 1; }
cmp "$t/ref.csv" "$t/a.csv"
$MSSPICE run "$deck" --digits 17 -o "$t/b.csv" --stats 2> "$t/err"
grep -q ' 0 enclosure solves;' "$t/err" || { cat "$t/err"; exit 1; }
! grep -q warning "$t/err"
cmp "$t/ref.csv" "$t/b.csv" || { echo "FAIL: the hit's output is not the uncached run's"; exit 1; }
# spl(w) and spl(t) alone, then beside each other and their sum at one point
sed 's/^\.print.*/.print ac spl(w, r=2) spl(t, r=2, angle=40, phi=90)/;/^+/d' "$deck" > "$t/alone.cir"
sed 's/^\.print.*/.print ac spl(w, t, r=2, angle=40, phi=90) spl(w, r=2) spl(t, r=2, angle=40, phi=90) spl(w, r=2, angle=40, phi=90)/;/^+/d' \
    "$deck" > "$t/beside.cir"
$MSSPICE run "$t/alone.cir" --no-cache --digits 17 -o "$t/alone.csv"
$MSSPICE run "$t/beside.cir" --digits 17 -o "$t/beside.csv"
cut -d, -f1,3,4 "$t/beside.csv" | tail -n +2 > "$t/x"
tail -n +2 "$t/alone.csv" | cmp -s - "$t/x" || { echo "FAIL: one radiator's field depends on the others printed"; exit 1; }
# a polar family: 13 angles, one body solution per frequency (the angles are
# post-processing of it), each variant's row the deck's own spl() at that angle
sed 's/^\.print.*/.param ang=0\n.step param ang -180 180 30\n.print ac spl(w, t, r=2, angle={ang})/;/^+/d' "$deck" > "$t/pol.cir"
$MSSPICE run "$t/pol.cir" --no-cache --digits 17 -o "$t/pol.csv" --stats 2> "$t/err"
grep -q '13 variants,.* 1 enclosure solves;' "$t/err" || { echo "FAIL: the polar family solved the body again"; cat "$t/err"; exit 1; }
sed 's/^\.print.*/.print ac spl(w, t, r=2, angle=120)/;/^+/d' "$deck" > "$t/one.cir"
$MSSPICE run "$t/one.cir" --no-cache --digits 17 -o "$t/one.csv"
awk -F, 'NR > 1 && $1 == 120 { sub(/^[^,]*,/, ""); print }' "$t/pol.csv" > "$t/x"
tail -n +2 "$t/one.csv" | cmp -s - "$t/x" || { echo "FAIL: the polar family's 120 degrees"; exit 1; }
# a kept mesh that names a node it does not have
e=$(ls "$t/cache"/*.field)
/usr/bin/python3 - "$e" <<'EOP'
import struct, sys
b = bytearray(open(sys.argv[1], 'rb').read())
klen = struct.unpack_from('<I', b, 24)[0]
at = 28 + klen
at += (16 - (at + 8) % 16) % 16 + 8      # the payload, on a multiple of 16: n, nf, 0, 0, Z, per frequency
n, nf = struct.unpack_from('<ii', b, at) # a length, 8 zeros, its bytes and zeros to a multiple of 16;
at += 16 + 16 * nf * n * n               # the meshes' length, 8 zeros, the meshes
for k in range(nf):
    at += 16 + struct.unpack_from('<Q', b, at)[0]
    at += (16 - at % 16) % 16
nm = struct.unpack_from('<Q', b, at)[0]
assert at + 16 + nm == len(b) - 8, 'the meshes are not last'
levels, nn = struct.unpack_from('<ii', b, at + 16)
assert levels >= 1
struct.pack_into('<i', b, at + 16 + 4 + 8 + 24 * nn, nn)   # level 0, facet 0's first node
open(sys.argv[1], 'wb').write(b)
EOP
/usr/bin/python3 tests/cli/cache_sum.py "$e"
$MSSPICE run "$deck" --digits 17 -o "$t/h.csv" --stats 2> "$t/err"
cmp "$t/ref.csv" "$t/h.csv"
grep -q "the cache entry $e is damaged (it holds another body's solutions): computed again and replaced" "$t/err" ||
    { cat "$t/err"; exit 1; }
grep -q ' 1 enclosure solves;' "$t/err"
$MSSPICE run "$deck" --digits 17 -o "$t/h.csv" --stats 2> "$t/err"
! grep -q damaged "$t/err" && grep -q ' 0 enclosure solves;' "$t/err"
cmp "$t/ref.csv" "$t/h.csv"
echo pass
