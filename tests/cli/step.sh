# .step: a stepped run's rows equal, byte for byte, separate runs of the
# same deck (without its .step lines) with -D for each variant: on SPICE
# decks, a loudspeaker deck, an FEA deck stepping a box volume (the FEA runs
# once) and one stepping the diaphragm's geometry (the FEA runs per
# variant); nested lines run the first outermost; list/lin/dec/oct values;
# any thread count gives the same bytes; raw output holds one plot a
# variant; diff matches rows by the stepped values and freq.
set -e
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
export MSSPICE_CACHE="$t/cache"

# equiv DECK ARGS...: the stepped run against one -D run per variant
equiv() {
    deck=$1; shift
    $MSSPICE run "$deck" --digits 17 "$@" -o "$t/stepped.csv" 2> "$t/err"
    grep -v '^\.step' "$deck" > "$t/plain.cir"
    ns=$(head -1 "$t/stepped.csv" | awk -F, '{for (i = 1; i <= NF; i++) if ($i == "freq") print i - 1}')
    names=$(head -1 "$t/stepped.csv" | cut -d, -f1-"$ns" | tr , ' ')
    # the variants' values, as printed (17 digits: the same doubles)
    tail -n +2 "$t/stepped.csv" | cut -d, -f1-"$ns" | uniq > "$t/variants"
    [ -s "$t/variants" ]
    : > "$t/separate.csv"
    while read -r vals; do
        set -- $(echo "$vals" | tr , ' ')
        defs=""
        for n in $names; do defs="$defs -D $n=$1"; shift; done
        $MSSPICE run "$t/plain.cir" --digits 17 $defs $EXTRA -o "$t/one.csv"
        tail -n +2 "$t/one.csv" | sed "s/^/$vals,/" >> "$t/separate.csv"
    done < "$t/variants"
    tail -n +2 "$t/stepped.csv" | cmp - "$t/separate.csv"
    echo "$deck: $(wc -l < "$t/variants") variants equal to their -D runs"
}

# a SPICE deck, two nested lines
cat > "$t/rc.cir" <<'EOF'
stepped RC
.param r=1k c=1u
V1 in 0 AC 1
R1 in out {r}
C1 out 0 {c}
L1 out x 1m
R2 x 0 {2*r}
.ac dec 10 10 100k
.print ac vdb(out) vp(out) v(x)
.step param r list 1k 2.2k 4.7k
.step param c 1u 3u 1u
.end
EOF
EXTRA= equiv "$t/rc.cir"
# first line outermost: r changes slowest
cut -d, -f1,2 "$t/stepped.csv" | uniq | tail -n +2 | head -4 > "$t/order"
[ "$(cut -d, -f1 "$t/order" | uniq | wc -l)" -eq 2 ] && [ "$(cut -d, -f2 "$t/order" | sort -u | wc -l)" -eq 3 ]

# a loudspeaker deck: the closed box's volume, and the sweep's bounds stepped too
sed -e 's/^\.ac .*/.param fstart=100\n.ac dec 50 {fstart} 20k\n.step param vb list 1u 2u 3.5u\n.step param fstart list 100 200/' \
    netlists/closed-box.cir > "$t/box.cir"
EXTRA= equiv "$t/box.cir"

# FEA: a box volume stepped beside the diaphragm (one FEA solve for all
# variants), then the diaphragm's dome height (one a variant)
cat > "$t/fea.cir" <<'EOF'
FEA-lumped microspeaker, coarse mesh
.options rho=1.21 c=343
.param hd=0.5m vbc=0.5e-6
.model dia shell63 (ncorr=0 hdome={hd} nsec=4 ndome=2 nroll=4 ncoil=2)
V1 1 0 AC 2
Re 1 2 7.76
YGYRATOR bl 2 0 m1 0 r=0.54
YZFEA zms m1 m2 model=dia
YTRANSFORMER sd m2 0 f b n=1.95691e-4
YRADIATOR rad f 0 a=6.2m
YCAVITY cbc b 0 v={vbc}
.ac dec 10 100 20k
.print ac zm(v1) spl(rad, r=0.05)
EOF
cp "$t/fea.cir" "$t/fea-box.cir"; echo '.step param vbc list 0.3e-6 0.5e-6 0.8e-6' >> "$t/fea-box.cir"
cp "$t/fea.cir" "$t/fea-geo.cir"; echo '.step param hd list 0.4m 0.6m' >> "$t/fea-geo.cir"
$MSSPICE run "$t/fea-box.cir" --no-cache --stats -o /dev/null 2> "$t/stats"
grep -q ' 3 variants,.* 1 FEA solves' "$t/stats" || { cat "$t/stats"; exit 1; }
$MSSPICE run "$t/fea-geo.cir" --no-cache --stats -o /dev/null 2> "$t/stats"
grep -q ' 2 variants,.* 2 FEA solves' "$t/stats" || { cat "$t/stats"; exit 1; }
EXTRA=--no-cache equiv "$t/fea-box.cir" --no-cache
EXTRA=--no-cache equiv "$t/fea-geo.cir" --no-cache

# the values of each form
cat > "$t/forms.cir" <<'EOF'
forms
.param a=1 b=1 c=1
R1 1 0 {a*b*c}
I1 0 1 AC 1
.ac list 1
.print ac vr(1)
.step param a 1 2 0.25
.step dec param b 1 100 2
.step oct param c 1 4 1
.end
EOF
$MSSPICE run "$t/forms.cir" -o "$t/forms.csv"
tail -n +2 "$t/forms.csv" | cut -d, -f1 | uniq | tr '\n' ' ' > "$t/a"
tail -n +2 "$t/forms.csv" | cut -d, -f2 | sort -g | uniq | tr '\n' ' ' > "$t/b"
tail -n +2 "$t/forms.csv" | cut -d, -f3 | sort -g | uniq | tr '\n' ' ' > "$t/c"
[ "$(cat "$t/a")" = "1.000000000e+00 1.250000000e+00 1.500000000e+00 1.750000000e+00 2.000000000e+00 " ]
[ "$(cat "$t/b")" = "1.000000000e+00 3.162277660e+00 1.000000000e+01 3.162277660e+01 1.000000000e+02 " ]
[ "$(cat "$t/c")" = "1.000000000e+00 2.000000000e+00 4.000000000e+00 " ]
[ "$(tail -n +2 "$t/forms.csv" | wc -l)" -eq 75 ]
# each row: v = a b c (I = 1 A into R = a b c)
awk -F, 'NR > 1 { d = $5 - $1 * $2 * $3; if (d < 0) d = -d; if (d > 1e-8 * $5) { print "row " NR ": " $0; bad = 1 } } END { exit bad }' "$t/forms.csv"

# any thread count: the same bytes
OMP_NUM_THREADS=1 $MSSPICE run "$t/rc.cir" -o "$t/j1.csv"
OMP_NUM_THREADS=2 $MSSPICE run "$t/rc.cir" -o "$t/j2.csv"
$MSSPICE run "$t/rc.cir" -j 3 -o "$t/j3.csv"
cmp "$t/j1.csv" "$t/j2.csv"
cmp "$t/j1.csv" "$t/j3.csv"

# raw: one plot a variant, each with the unknowns of its -D run
$MSSPICE run "$t/rc.cir" --format raw -o "$t/all.raw"
[ "$(grep -c '^Plotname: AC Analysis' "$t/all.raw")" -eq 9 ]
grep -q '^Title: stepped RC (r=2200, c=3e-06)' "$t/all.raw"
grep -v '^\.step' "$t/rc.cir" > "$t/plain.cir"
$MSSPICE run "$t/plain.cir" -D r=2.2k -D c=3u --format raw -o "$t/one.raw"
awk '/^Title: stepped RC \(r=2200, c=3e-06\)/ { on = 1 } on && /^Values:/ { v = 1; next } on && v && /^Title:/ { exit } on && v' "$t/all.raw" > "$t/a.vals"
awk '/^Values:/ { v = 1; next } v' "$t/one.raw" > "$t/b.vals"
cmp "$t/a.vals" "$t/b.vals"

# diff: rows matched by the stepped values and freq, in any order
$MSSPICE run "$t/rc.cir" -o "$t/a.csv"
$MSSPICE diff "$t/a.csv" "$t/a.csv" > "$t/out"
grep -q '^equal: 4 columns, 369 points' "$t/out"
{ head -1 "$t/a.csv"; tail -n +2 "$t/a.csv" | sort -r; } > "$t/shuffled.csv"
$MSSPICE diff "$t/shuffled.csv" "$t/a.csv" > /dev/null
awk -F, 'BEGIN { OFS = "," } NR == 100 { $4 = $4 + 1 } { print }' "$t/a.csv" > "$t/c.csv"
st=0; $MSSPICE diff "$t/c.csv" "$t/a.csv" > "$t/out" || st=$?
[ $st -eq 1 ]
want=$(sed -n 100p "$t/a.csv" | awk -F, '{ printf "r=%.10g, c=%.10g, %.10g Hz", $1, $2, $3 }')
grep -q "^vdb(out): 1 of 369 points differ; worst at $want" "$t/out" || { cat "$t/out"; echo "want $want"; exit 1; }
grep -v '^\.step param c' "$t/rc.cir" > "$t/fewer.cir"
$MSSPICE run "$t/fewer.cir" -o "$t/d.csv"
st=0; $MSSPICE diff "$t/d.csv" "$t/a.csv" 2> "$t/err" || st=$?
[ $st -eq 2 ] && grep -q "column 'c' is in $t/a.csv, not in $t/d.csv" "$t/err"
echo pass
