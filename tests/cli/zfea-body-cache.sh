#!/bin/sh
# A diaphragm on an enclosure in the disk cache: its velocity shapes are
# right-hand sides of the body's solve, kept in the body's entry; the second
# run reads it (no enclosure solve, the same bytes), a change to the
# diaphragm's model (its shapes) or to its place is another body, a change
# to the circuit alone is not.
set -e
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
export MSSPICE_CACHE="$t/cache"
deck="$t/box.cir"
cat > "$deck" <<'EOD'
* a clamped disc and a port on a small box
.options validity=off
.model p shell63 (geometry=disc a=8m e=4g nu=0.3 rho=1000 t=0.1m nc=4 nr=4 drive=all radiate=all zeta=0.02)
.model cab enclosure (shape=box w=0.04 h=0.05 d=0.03)
V1 a 0 AC 1
R1 a c 4
YZFEA2 dia c 0 0 0 model=p enclosure=cab y=-0.01
R2 a b 50
YRADIATOR port b 0 a=4m enclosure=cab y=0.015
.ac lin 3 1k 3k
.print ac spl(dia, r=0.5) spl(dia, port, r=0.5, angle=40) swl(dia, port) di(dia) i(R1)
.end
EOD
$MSSPICE run "$deck" -o "$t/a.csv" --stats 2> "$t/err"
grep -q ' 1 enclosure solves;' "$t/err" || { cat "$t/err"; exit 1; }
[ "$(ls "$t/cache" | grep -c '\.field$')" -eq 1 ]
$MSSPICE run "$deck" -o "$t/b.csv" --stats 2> "$t/err"
grep -q ' 0 enclosure solves;' "$t/err" || { cat "$t/err"; exit 1; }
! grep -q warning "$t/err"
cmp "$t/a.csv" "$t/b.csv"
$MSSPICE run "$deck" --no-cache -o "$t/c.csv" 2> /dev/null
cmp "$t/a.csv" "$t/c.csv"
# the circuit alone: the entry read
sed 's/R2 a b 50/R2 a b 20/' "$deck" > "$t/circuit.cir"
$MSSPICE run "$t/circuit.cir" -o "$t/d.csv" --stats 2> "$t/err"
grep -q ' 0 enclosure solves;' "$t/err" && ! cmp -s "$t/a.csv" "$t/d.csv"
# another film (other shapes), another place: other bodies
sed 's/e=4g/e=5g/' "$deck" > "$t/film.cir"
$MSSPICE run "$t/film.cir" -o "$t/e.csv" --stats 2> "$t/err"
grep -q ' 1 enclosure solves;' "$t/err" || { cat "$t/err"; exit 1; }
sed 's/y=-0.01$/y=-0.012/' "$deck" > "$t/moved.cir"
$MSSPICE run "$t/moved.cir" -o "$t/m.csv" --stats 2> "$t/err"
grep -q ' 1 enclosure solves;' "$t/err" || { cat "$t/err"; exit 1; }
[ "$(ls "$t/cache" | grep -c '\.field$')" -eq 3 ]
echo ok
