# The FEA result cache: the second run reads it (same output), a deck that
# changes only the enclosure reuses it, a changed model adds an entry,
# --no-cache recomputes the same numbers and writes nothing; a cache
# directory with a path of 2,500 characters holds its entry (paths were cut
# at 2,200) and the second run reads it; an entry with one byte flipped,
# cut short, with another key, copied under another entry's name or with
# bytes past its end is reported as damaged, computed again (the same
# numbers) and replaced; a bit flipped in any field (the magic, the key's
# hash, the key's length and bytes, the payload's length, the count, the
# warped-element count, the first, a middle and the last value, the
# checksum) is caught; an entry
# forged to collide (another model's entry under this one's name with this
# one's hash and a valid checksum) is told apart by the key it keeps;
# two runs writing the same entry at once both give the uncached numbers
# and leave one whole entry that a third run reads without a warning.
set -e
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
export MSSPICE_CACHE="$t/cache"
deck=netlists/microspeaker-fea.cir
$MSSPICE run $deck -o "$t/a.csv"
[ "$(ls "$t/cache" | wc -l)" -eq 1 ]
$MSSPICE run $deck -o "$t/b.csv"
cmp "$t/a.csv" "$t/b.csv"
sed 's/YCAVITY cbc b 0 v=0.5e-6/YCAVITY cbc b 0 v=0.8e-6/' $deck > "$t/enclosure.cir"
$MSSPICE run "$t/enclosure.cir" -o "$t/c.csv"
[ "$(ls "$t/cache" | wc -l)" -eq 1 ]
! cmp -s "$t/a.csv" "$t/c.csv"
sed 's/.model dia shell63 (ncorr=0)/.model dia shell63 (ncorr=0 hdome=0.6m)/' $deck > "$t/dome.cir"
$MSSPICE run "$t/dome.cir" -o "$t/d.csv"
[ "$(ls "$t/cache" | wc -l)" -eq 2 ]
rm -rf "$t/cache"
$MSSPICE run $deck --no-cache -o "$t/e.csv"
cmp "$t/a.csv" "$t/e.csv"
[ ! -d "$t/cache" ] || [ "$(ls "$t/cache" | wc -l)" -eq 0 ]
# damaged entries: a warning naming why, the clean numbers, the entry replaced
damage() {   # $1 = what is done to the entry (a python expression on bytes b), $2 = the reason in the warning
    rm -rf "$t/cache"
    $MSSPICE run $deck -o /dev/null 2> /dev/null
    e=$(ls "$t/cache"/*.zfea)
    python3 -c "import sys; b = bytearray(open(sys.argv[1], 'rb').read()); b = $1; open(sys.argv[1], 'wb').write(b)" "$e"
    $MSSPICE run $deck -o "$t/h.csv" 2> "$t/err"
    cmp "$t/a.csv" "$t/h.csv"
    grep -q "warning: model 'dia': the FEA cache entry $e is damaged ($2): computed again and replaced" "$t/err" ||
        { echo "no warning for: $2"; cat "$t/err"; exit 1; }
    $MSSPICE run $deck -o "$t/h.csv" 2> "$t/err"
    ! grep -q damaged "$t/err"
}
damage "b[:-100] + bytes([b[-100] ^ 1]) + b[-99:]" "its checksum does not match its content"
damage "b[:len(b) // 2]" "it is cut short"
damage "b[:16] + bytes([b[16] ^ 0xff]) + b[17:]" "it was made for another model or sweep"
damage "b + b'x'" "it runs past its end"
# a bit flipped in each field: whichever check sees it, the entry is not read
rm -rf "$t/cache"
$MSSPICE run $deck -o /dev/null 2> /dev/null
e=$(ls "$t/cache"/*.zfea)
cp "$e" "$t/good"
size=$(wc -c < "$t/good")
klen=$(python3 -c "import struct, sys; print(struct.unpack_from('<I', open(sys.argv[1], 'rb').read(), 24)[0])" "$t/good")
k=$((28 + klen))   # the payload's length (8 bytes), after the key's bytes; the count at k + 8
for at in 0 15 16 23 24 27 28 $((k - 1)) $k $((k + 3)) $((k + 4)) $((k + 7)) $((k + 8)) $((k + 11)) $((k + 12)) \
          $((k + 15)) $((k + 16)) $((k + 31)) $((size / 2)) \
          $((size - 9)) $((size - 8)) $((size - 1)); do
    python3 -c "import sys; b = bytearray(open(sys.argv[1], 'rb').read()); b[int(sys.argv[3])] ^= 0x10; open(sys.argv[2], 'wb').write(b)" \
        "$t/good" "$e" "$at"
    $MSSPICE run $deck -o "$t/h.csv" 2> "$t/err"
    cmp "$t/a.csv" "$t/h.csv" || { echo "a bit flipped at byte $at of $size changed the output"; exit 1; }
    grep -q "warning: model 'dia': the FEA cache entry $e is damaged (" "$t/err" ||
        { echo "no warning for a bit flipped at byte $at of $size"; cat "$t/err"; exit 1; }
done
# an entry copied under another model's name
rm -rf "$t/cache"
$MSSPICE run $deck -o /dev/null 2> /dev/null
$MSSPICE run "$t/dome.cir" -o /dev/null 2> /dev/null
[ "$(ls "$t/cache" | wc -l)" -eq 2 ]
first=$(ls "$t/cache"/*.zfea | head -1) second=$(ls "$t/cache"/*.zfea | tail -1)
cp "$first" "$t/first"; cp "$t/first" "$second"; cp "$t/first" "$t/copied"
$MSSPICE run $deck -o "$t/h.csv" 2> "$t/err"; $MSSPICE run "$t/dome.cir" -o "$t/i.csv" 2>> "$t/err"
cmp "$t/a.csv" "$t/h.csv" && cmp "$t/d.csv" "$t/i.csv"
[ "$(grep -c "is damaged (it was made for another model or sweep): computed again and replaced" "$t/err")" -eq 1 ] ||
    { echo "no warning for an entry under another's name"; cat "$t/err"; exit 1; }
# a collision: the dome model's entry holds the first model's values, with
# the dome's hash and a checksum that matches (XXH3 64 over every byte
# before it, as every format computes it): only the key kept in the entry
# tells them apart
rm -rf "$t/cache"
$MSSPICE run $deck -o /dev/null 2> /dev/null
mine=$(ls "$t/cache"/*.zfea)
$MSSPICE run "$t/dome.cir" -o /dev/null 2> /dev/null
dome=$(ls "$t/cache"/*.zfea | grep -v "$mine")
cp "$mine" "$dome"
python3 - "$dome" <<'EOP'
import struct, sys
b = bytearray(open(sys.argv[1], 'rb').read())
b[16:24] = struct.pack('<Q', int(sys.argv[1].split('/')[-1].split('.')[0], 16))
open(sys.argv[1], 'wb').write(b)
EOP
python3 tests/cli/cache_sum.py "$dome"
$MSSPICE run "$t/dome.cir" -o "$t/i.csv" 2> "$t/err"
cmp "$t/d.csv" "$t/i.csv" || { echo "a forged collision returned another model's impedance"; exit 1; }
grep -q "is damaged (it was made for another model or sweep): computed again and replaced" "$t/err" ||
    { echo "no warning for a forged collision"; cat "$t/err"; exit 1; }
# two runs writing one entry at once, three times over
for round in 1 2 3; do
    rm -rf "$t/cache"
    $MSSPICE run $deck -o "$t/p1.csv" 2> "$t/e1" & p1=$!
    $MSSPICE run $deck -o "$t/p2.csv" 2> "$t/e2" & p2=$!
    wait $p1; wait $p2
    cmp "$t/a.csv" "$t/p1.csv" && cmp "$t/a.csv" "$t/p2.csv"
    [ "$(ls -A "$t/cache" | wc -l)" -eq 1 ] || { echo "two writers left: $(ls -A "$t/cache")"; exit 1; }
    $MSSPICE run $deck -o "$t/p3.csv" --stats 2> "$t/e3"
    cmp "$t/a.csv" "$t/p3.csv"
    ! grep -q "damaged\|warning" "$t/e1" "$t/e2" "$t/e3" && grep -q ' 0 FEA solves;' "$t/e3" ||
        { cat "$t/e1" "$t/e2" "$t/e3"; exit 1; }
done
long="$t/$(printf 'd%.0s' $(seq 200))"
for i in 1 2 3 4 5 6 7 8 9 10 11; do long="$long/$(printf 'c%.0s' $(seq 220))"; done
[ ${#long} -gt 2500 ]
MSSPICE_CACHE="$long" $MSSPICE run $deck -o "$t/f.csv" --stats 2> "$t/err1"
[ "$(ls "$long" | grep -c '\.zfea$')" -eq 1 ] || { echo "no entry in the long cache directory"; exit 1; }
MSSPICE_CACHE="$long" $MSSPICE run $deck -o "$t/g.csv" --stats 2> "$t/err2"
cmp "$t/a.csv" "$t/g.csv"
grep -q ' 1 FEA solves;' "$t/err1" && grep -q ' 0 FEA solves;' "$t/err2" || { grep '^msspice:' "$t/err1" "$t/err2"; exit 1; }
echo pass
