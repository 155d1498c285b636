#!/bin/sh
# .if blocks and variants: a variant (-D, .step) that keeps every decision
# runs, and its result equals the deck written out with the chosen
# elements; one that would change a decision is an error naming the .if.
set -u
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
cat > "$t/if.cir" <<'EOD'
conditional divider
.param mode=2 rv=1k
V1 in 0 AC 1
.if (mode == 1)
R1 in out {rv}
.elseif (mode == 2)
R1 in out {2*rv}
.else
R1 in out 5k
.endif
R2 out 0 1k
.ac lin 2 1k 2k
.print ac vm(out)
.end
EOD
sed -e '/^\.if/,/^\.endif/d' -e 's/^R2 /R1 in out {2*rv}\nR2 /' "$t/if.cir" > "$t/plain.cir"
for d in rv=1k rv=3k; do
    $MSSPICE run "$t/if.cir" -D $d -o "$t/a.csv" 2> "$t/err" && [ ! -s "$t/err" ] || { cat "$t/err"; exit 1; }
    $MSSPICE run "$t/plain.cir" -D $d -o "$t/b.csv" || exit 1
    cmp "$t/a.csv" "$t/b.csv" || { echo "-D $d: .if deck differs from the plain deck"; exit 1; }
done
# rv=3k: R1 = 6k, vm(out) = 1/7
grep -q '^1.000000000e+03,1.428571429e-01$' "$t/a.csv" || { cat "$t/a.csv"; exit 1; }
$MSSPICE run "$t/if.cir" -D mode=1 -o "$t/c.csv" 2> "$t/err"; [ $? -ne 0 ] || { echo "-D mode=1 ran"; exit 1; }
grep -q "if.cir:4:1: error: this variant's parameters make the condition true" "$t/err" || { cat "$t/err"; exit 1; }
printf '.step param mode list 2 3\n' > "$t/step.inc"
sed 's/^\.end$/.include step.inc\n.end/' "$t/if.cir" > "$t/step.cir"
$MSSPICE run "$t/step.cir" -o "$t/d.csv" 2> "$t/err"; [ $? -ne 0 ] || { echo "stepping mode ran"; exit 1; }
grep -q "error: this variant's parameters make the condition false" "$t/err" || { cat "$t/err"; exit 1; }
echo ok
