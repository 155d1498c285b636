# An enclosure's BEM sweep gives the same bytes on any number of threads:
# the frequencies are solved in parallel, each one's LAPACK calls one at a
# time (the serial OpenBLAS is not safe to enter from two threads at once,
# field/bem.c). A race there shows now and then, not on every run: the
# sweep runs twice on 2 threads and once on 3, against 1 thread.
set -e
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
cat > "$t/box.cir" <<'EOD'
* a coarse box, a radiator on its front and one on its back
.model cab enclosure (shape=box w=0.2 h=0.3 d=0.25)
V1 a 0 AC 1
R1 a b 10
YRADIATOR w b 0 a=50m enclosure=cab y=-0.03
R2 a c 20
YRADIATOR t c 0 a=40m enclosure=cab face=back
.ac lin 24 20 300
.print ac spl(w, t, r=2) spl(w, t, r=1, angle=120) swl(w, t) di(w, t) i(R1)
.end
EOD
$MSSPICE run "$t/box.cir" --no-cache -j 1 -o "$t/1.csv"
[ "$(wc -l < "$t/1.csv")" -eq 25 ]
for j in 2 3 2; do
    $MSSPICE run "$t/box.cir" --no-cache -j $j -o "$t/j.csv"
    cmp "$t/1.csv" "$t/j.csv" || { echo "-j $j differs from -j 1"; diff "$t/1.csv" "$t/j.csv" | head; exit 1; }
done
echo pass
