# An enclosure's BEM solutions in the disk cache: the second run reads them
# (no enclosure solve, the same output bytes); --no-cache recomputes the same
# bytes and writes nothing; a variant that changes only the circuit keeps the
# entry, a moved radiator adds one; an entry with a bit flipped, cut short,
# with bytes past its end, of another deck, of the FEA's, or forged with a
# valid checksum around a payload of another body, is reported as damaged,
# computed again (the same bytes) and replaced; the sphere's series (a closed
# form) writes no entry.
set -e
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
.ac lin 4 0 300
.print ac spl(w, t, r=2) spl(w, t, r=1, angle=120) swl(w, t) di(w, t) i(R1)
.end
EOD
$MSSPICE run "$deck" -o "$t/a.csv" --stats 2> "$t/err"
grep -q ' 1 enclosure solves;' "$t/err" || { cat "$t/err"; exit 1; }
[ "$(ls "$t/cache" | grep -c '\.field$')" -eq 1 ]
$MSSPICE run "$deck" -o "$t/b.csv" --stats 2> "$t/err"
grep -q ' 0 enclosure solves;' "$t/err" || { cat "$t/err"; exit 1; }
! grep -q warning "$t/err"
cmp "$t/a.csv" "$t/b.csv"
rm -rf "$t/cache"
$MSSPICE run "$deck" --no-cache -o "$t/c.csv" --stats 2> "$t/err"
cmp "$t/a.csv" "$t/c.csv"
grep -q ' 1 enclosure solves;' "$t/err"
[ ! -d "$t/cache" ] || [ "$(ls "$t/cache" | wc -l)" -eq 0 ]
# a circuit change reads the entry; a moved radiator is another body
sed 's/R2 a c 20/R2 a c 5/' "$deck" > "$t/circuit.cir"
$MSSPICE run "$deck" -o /dev/null 2> /dev/null
$MSSPICE run "$t/circuit.cir" -o "$t/d.csv" --stats 2> "$t/err"
grep -q ' 0 enclosure solves;' "$t/err" && ! cmp -s "$t/a.csv" "$t/d.csv"
sed 's/y=0.08/y=0.07/' "$deck" > "$t/moved.cir"
$MSSPICE run "$t/moved.cir" -o "$t/m.csv" --stats 2> "$t/err"
grep -q ' 1 enclosure solves;' "$t/err"
[ "$(ls "$t/cache" | grep -c '\.field$')" -eq 2 ]
# damaged entries: a warning naming why, the clean bytes, the entry replaced
damage() {   # $1 = what is done to the entry (a python expression on bytes b), $2 = the reason in the warning
    rm -rf "$t/cache"
    $MSSPICE run "$deck" -o /dev/null 2> /dev/null
    e=$(ls "$t/cache"/*.field)
    /usr/bin/python3 -c "import sys; b = bytearray(open(sys.argv[1], 'rb').read()); b = $1; open(sys.argv[1], 'wb').write(b)" "$e"
    $MSSPICE run "$deck" -o "$t/h.csv" --stats 2> "$t/err"
    cmp "$t/a.csv" "$t/h.csv"
    grep -q "$deck:2:8: warning: enclosure 'cab': the cache entry $e is damaged ($2): computed again and replaced" \
        "$t/err" || { echo "no warning for: $2"; cat "$t/err"; exit 1; }
    grep -q ' 1 enclosure solves;' "$t/err"
    $MSSPICE run "$deck" -o "$t/h.csv" --stats 2> "$t/err"
    ! grep -q damaged "$t/err" && grep -q ' 0 enclosure solves;' "$t/err"
}
damage "b[:-100] + bytes([b[-100] ^ 1]) + b[-99:]" "its checksum does not match its content"
damage "b[:len(b) // 2]" "it is cut short"
damage "b[:20] + bytes([b[20] ^ 0x40]) + b[21:]" "it was made for another model or sweep"
damage "b + b'x'" "it runs past its end"
damage "b'MSSPICE-ZFEA-5\\n\\0' + b[16:]" "it is not a cache entry"
damage "b[:len(b) // 3] + bytes([b[len(b) // 3] ^ 0x80]) + b[len(b) // 3 + 1:]" "its checksum does not match its content"
# an entry of the format before (MSSPICE-FLD-2) is no entry: solved again,
# without a warning, and replaced by one of this format
rm -rf "$t/cache"
$MSSPICE run "$deck" -o /dev/null 2> /dev/null
e=$(ls "$t/cache"/*.field)
/usr/bin/python3 -c "import sys; b = open(sys.argv[1], 'rb').read(); open(sys.argv[1], 'wb').write(b'MSSPICE-FLD-2\\n\\0\\0' + b[16:])" "$e"
$MSSPICE run "$deck" -o "$t/h.csv" --stats 2> "$t/err"
cmp "$t/a.csv" "$t/h.csv"
! grep -q warning "$t/err" && grep -q ' 1 enclosure solves;' "$t/err" || { echo "an earlier format's entry was not solved again quietly"; cat "$t/err"; exit 1; }
head -c 16 "$e" | od -c | grep -q 'M   S   S   P   I   C   E   -   F   L   D   -   3  \\n' || { echo "the entry was not replaced"; exit 1; }
# the moved deck's entry copied under this deck's name: another key
rm -rf "$t/cache"
$MSSPICE run "$t/moved.cir" -o /dev/null 2> /dev/null
other=$(ls "$t/cache"/*.field)
$MSSPICE run "$deck" -o /dev/null 2> /dev/null
mine=$(ls "$t/cache"/*.field | grep -v "$other")
cp "$other" "$mine"
$MSSPICE run "$deck" -o "$t/h.csv" 2> "$t/err"
cmp "$t/a.csv" "$t/h.csv"
grep -q "the cache entry $mine is damaged (it was made for another model or sweep): computed again and replaced" "$t/err" ||
    { cat "$t/err"; exit 1; }
# a forged entry: the right key and a valid checksum (cache_sum.py) around
# a payload that claims one frequency's solution on another mesh (its facet
# count changed): the solutions are checked as well
/usr/bin/python3 - "$mine" <<'EOP'
import struct, sys
b = bytearray(open(sys.argv[1], 'rb').read())
klen = struct.unpack_from('<I', b, 24)[0]
at = 28 + klen
at += (16 - (at + 8) % 16) % 16 + 8      # the payload, on a multiple of 16: n, nf, 0, 0, Z, then per
n, nf = struct.unpack_from('<ii', b, at) # frequency a length, 8 zeros and its bytes
at += 16 + 16 * nf * n * n
at += 16                                 # 0 Hz: no solution
# 100 Hz: its length and 8 zeros, then its level, facet count, 8 zeros and pressures
struct.pack_into('<i', b, at + 20, struct.unpack_from('<i', b, at + 20)[0] + 1)
open(sys.argv[1], 'wb').write(b)
EOP
/usr/bin/python3 tests/cli/cache_sum.py "$mine"
$MSSPICE run "$deck" -o "$t/h.csv" 2> "$t/err"
cmp "$t/a.csv" "$t/h.csv"
grep -q "the cache entry $mine is damaged (it holds another body's solutions): computed again and replaced" "$t/err" ||
    { cat "$t/err"; exit 1; }
rm -rf "$t/cache"
# the sphere's series is a closed form: no entry
sed 's/shape=box w=0.2 h=0.3 d=0.25/shape=sphere r=0.15/;s/ y=-0.03//;s/ y=0.08/ face=back/' "$deck" > "$t/sphere.cir"
$MSSPICE run "$t/sphere.cir" -o "$t/s1.csv" --stats 2> "$t/err"
grep -q ' 1 enclosure solves;' "$t/err"
[ ! -d "$t/cache" ] || [ "$(ls "$t/cache" | wc -l)" -eq 0 ]
echo pass
