#!/bin/sh
# msspice spin: a point source in full space is the same in every
# direction (every curve its on-axis level, both indices 0: the weights sum
# to one, the groups are energy means); a cap on a sphere: spl(on) and
# spl(lw) are the deck's own spl() and lw() at the same distance, the
# indices positive and growing with frequency; the errors (no spl(), a flow
# in half space heard behind its baffle). msspice plot --polar draws a
# stepped-angle sweep and refuses a sweep stepped over nothing.
set -u
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
cat > "$t/pt.cir" <<'EOD'
a point source in full space
.options space=full
I1 0 a AC 1m
R1 a 0 1
.ac list 100 1k 10k
.print ac spl(r1, r=2)
.end
EOD
$MSSPICE spin "$t/pt.cir" -o "$t/pt.csv" 2> "$t/err" && [ ! -s "$t/err" ] || { cat "$t/err"; exit 1; }
head -1 "$t/pt.csv" | grep -qx 'freq,spl(on),spl(lw),spl(er),spl(sp),spl(pir),di(sp),di(er),spl(floor),spl(ceiling),spl(front),spl(side),spl(rear)' ||
    { echo "FAIL: header"; head -1 "$t/pt.csv"; exit 1; }
awk -F, 'NR > 1 { n++; for (c = 3; c <= 13; c++) { want = (c == 7 || c == 8) ? 0 : $2; d = $c - want; if (d < 0) d = -d;
    if (d > 1e-9) { print "FAIL: point source " $1 " Hz: column " c " is " $c ", want " want; bad = 1 } } }
    END { if (n != 3) { print "FAIL: " n " rows"; bad = 1 } exit bad }' "$t/pt.csv" || exit 1
cat > "$t/cap.cir" <<'EOD'
a cap on a sphere
.model ball enclosure (shape=sphere r=0.1)
I1 0 1 ac 1m
YRADIATOR w 1 0 a=0.03 enclosure=ball
.ac list 100 1k 5k
.print ac spl(w, r=2) lw(w, r=2)
.end
EOD
$MSSPICE spin "$t/cap.cir" -o "$t/cap.csv" 2> "$t/err" && [ ! -s "$t/err" ] || { cat "$t/err"; exit 1; }
$MSSPICE run "$t/cap.cir" -o "$t/run.csv" || exit 1
paste -d, "$t/cap.csv" "$t/run.csv" | awk -F, 'NR > 1 { d1 = $2 - $15; d2 = $3 - $16; if (d1 < 0) d1 = -d1; if (d2 < 0) d2 = -d2;
    if (d1 > 1e-9 || d2 > 1e-9) { print "FAIL: cap " $1 " Hz: on " $2 " / " $15 ", lw " $3 " / " $16; bad = 1 }
    if (!($7 > prev)) { print "FAIL: cap " $1 " Hz: SPDI " $7 " not above " prev; bad = 1 } prev = $7 }
    END { exit bad }' || exit 1
# -r: another distance, the deck's own spl() at it
$MSSPICE spin "$t/cap.cir" -r 3 -o "$t/cap3.csv" || exit 1
sed 's/r=2)/r=3)/' "$t/cap.cir" > "$t/cap3.cir"
$MSSPICE run "$t/cap3.cir" -o "$t/run3.csv" || exit 1
paste -d, "$t/cap3.csv" "$t/run3.csv" | awk -F, 'NR > 1 { d = $2 - $15; if (d < 0) d = -d; if (d > 1e-9) { print "FAIL: -r 3"; exit 1 } }' || exit 1
# errors
sed 's/^.print.*/.print ac v(1)/' "$t/cap.cir" > "$t/nospl.cir"
$MSSPICE spin "$t/nospl.cir" > /dev/null 2> "$t/err"; st=$?
[ $st -eq 2 ] && grep -q 'error: msspice spin needs a printed spl()' "$t/err" || { echo "FAIL: no spl: exit $st"; cat "$t/err"; exit 1; }
sed 's/enclosure=ball/model=exact/' "$t/cap.cir" > "$t/baffle.cir"
$MSSPICE spin "$t/baffle.cir" > /dev/null 2> "$t/err"; st=$?
[ $st -eq 2 ] && grep -q 'behind the baffle' "$t/err" || { echo "FAIL: baffle: exit $st"; cat "$t/err"; exit 1; }
# a stepped deck: one block of rows a variant after its stepped value, each
# block that of the deck run alone with that value (the sphere's size)
sed 's/^.model ball.*/.param rb=0.1\n.step param rb list 0.1 0.15\n.model ball enclosure (shape=sphere r={rb})/' "$t/cap.cir" > "$t/stp.cir"
$MSSPICE spin "$t/stp.cir" -o "$t/stp.csv" 2> "$t/err" && [ ! -s "$t/err" ] || { echo "FAIL: stepped spin"; cat "$t/err"; exit 1; }
[ "$(head -1 "$t/stp.csv")" = "rb,$(head -1 "$t/cap.csv")" ] || { echo "FAIL: stepped header"; head -1 "$t/stp.csv"; exit 1; }
for rb in 0.1 0.15; do
    sed "s/^.model ball.*/.model ball enclosure (shape=sphere r=$rb)/" "$t/cap.cir" > "$t/one.cir"
    $MSSPICE spin "$t/one.cir" -o "$t/one.csv" || exit 1
    awk -F, -v rb=$rb 'NR > 1 && $1 == rb { sub(/^[^,]*,/, ""); print }' "$t/stp.csv" > "$t/blk.csv"
    tail -n +2 "$t/one.csv" | cmp -s - "$t/blk.csv" || { echo "FAIL: stepped spin, rb=$rb: not the deck's own"; exit 1; }
done
[ "$(wc -l < "$t/stp.csv")" -eq 7 ] || { echo "FAIL: stepped rows"; exit 1; }
# the environment's settings as msspice run takes them: a BEM box's solutions
# go to $MSSPICE_CACHE, which msspice run then reads (no enclosure solve)
cat > "$t/box.cir" <<'EOD'
two mouths on a coarse box
.model cab enclosure (shape=box w=0.2 h=0.3 d=0.25)
V1 a 0 AC 1
R1 a b 10
YRADIATOR w b 0 a=50m enclosure=cab y=-0.03
.ac lin 3 100 300
.print ac spl(w, r=2)
.end
EOD
MSSPICE_CACHE="$t/cache" $MSSPICE spin "$t/box.cir" -o "$t/box.csv" || exit 1
[ "$(ls "$t/cache" 2> /dev/null | grep -c '\.field$')" -eq 1 ] || { echo "FAIL: spin wrote no entry in \$MSSPICE_CACHE"; exit 1; }
MSSPICE_CACHE="$t/cache" $MSSPICE run "$t/box.cir" -o /dev/null --stats 2> "$t/err" || exit 1
grep -q ' 0 enclosure solves;' "$t/err" || { echo "FAIL: msspice run did not read spin's entry"; cat "$t/err"; exit 1; }
# the polar map
cat > "$t/pol.cir" <<'EOD'
a polar family
.param ang=0
.model ball enclosure (shape=sphere r=0.1)
I1 0 1 ac 1m
YRADIATOR w 1 0 a=0.03 enclosure=ball
.step param ang -180 180 30
.ac dec 5 100 10k
.print ac spl(w, r=2, angle={ang})
.end
EOD
$MSSPICE run "$t/pol.cir" -o "$t/pol.csv" || exit 1
[ "$(wc -l < "$t/pol.csv")" -eq $((13 * 11 + 1)) ] || { echo "FAIL: polar family rows"; exit 1; }
$MSSPICE plot "$t/pol.csv" --polar -o "$t/pol.png" 2> "$t/err" && [ -s "$t/pol.png" ] && [ ! -s "$t/err" ] ||
    { echo "FAIL: --polar"; cat "$t/err"; exit 1; }
$MSSPICE plot "$t/pol.csv" --polar --script "$t/pol.gp" -o "$t/p.png" || exit 1
grep -q 'with pm3d' "$t/pol.gp" && [ -s "$t/pol.gp.polar.dat" ] || { echo "FAIL: --polar --script"; exit 1; }
$MSSPICE plot "$t/run.csv" --polar -o "$t/x.png" 2> "$t/err"; st=$?
[ $st -eq 2 ] && grep -q 'error: --polar draws one sweep stepped over one parameter' "$t/err" ||
    { echo "FAIL: --polar unstepped: exit $st"; cat "$t/err"; exit 1; }
echo pass
