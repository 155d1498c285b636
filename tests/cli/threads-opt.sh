#!/bin/sh
# -j N and -jN are one option (as -D NAME=V and -DNAME=V are), on run and
# spin: the same bytes as -j N; a value that is no positive integer is an
# error with exit status 2, attached or not.
set -u
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
fail=0
cat > "$t/rc.cir" << 'EOD'
rc low-pass
V1 1 0 AC 1
R1 1 2 1k
C1 2 0 1u
.ac dec 20 10 10k
.print ac vdb(2) vp(2)
.end
EOD
$MSSPICE run "$t/rc.cir" -j 2 -o "$t/a.csv" || fail=1
$MSSPICE run "$t/rc.cir" -j2 -o "$t/b.csv" || fail=1
$MSSPICE run "$t/rc.cir" -j1 -o "$t/c.csv" || fail=1
cmp -s "$t/a.csv" "$t/b.csv" && cmp -s "$t/a.csv" "$t/c.csv" || { echo "-j2 / -j 2 / -j1 differ"; fail=1; }
for bad in -j0 -j1.5 -jx "-j -1"; do
    # shellcheck disable=SC2086
    $MSSPICE run "$t/rc.cir" $bad -o "$t/d.csv" 2> "$t/err"
    rc=$?
    [ $rc -eq 2 ] && grep -q "^msspice: error: -j" "$t/err" || { echo "$bad: exit $rc"; cat "$t/err"; fail=1; }
done
$MSSPICE run "$t/rc.cir" -j 2> "$t/err"; [ $? -eq 2 ] || { echo "-j without a value: not exit 2"; fail=1; }
grep -q "unknown option '-j'" "$t/err" || { echo "-j without a value:"; cat "$t/err"; fail=1; }
$MSSPICE spin -j0 "$t/rc.cir" 2> "$t/err"; [ $? -eq 2 ] && grep -q "^msspice: error: -j must be a positive integer" "$t/err" \
    || { echo "spin -j0:"; cat "$t/err"; fail=1; }
[ $fail -eq 0 ] && echo pass
exit $fail
