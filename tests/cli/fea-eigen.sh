#!/bin/sh
# The two eigensolvers of the modal basis, eigen=block (the default, block
# Lanczos) and eigen=lanczos (ARPACK's), on the same models: they are
# different computations (their 16-digit outputs differ in the last digits)
# of the same modes, so their eigenfrequencies agree to 1e-9 relative and
# the shipped microspeaker's Z(f) and SPL to 1e-7 (msspice diff). Three
# kinds of structure: the microspeaker (clamped rim, coil held sideways:
# degenerate pairs), a clamped disc, and a free rectangular plate (six
# rigid-body modes near 0 Hz beside elastic ones: the block solver hands it
# to ARPACK's, and the two agree to 1e-6 of the first elastic frequency).
# A bad eigen= word is an error that names the choices.
set -u
MSSPICE=${MSSPICE:-build/msspice}
top=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
bad() { echo "FAIL: $*"; fail=1; }

# $1 = name, $2 = card without eigen=, $3 = modes; $4 = tolerance of the frequencies relative to the
# largest of mode $5 and their own (the rigid-body modes: against the first elastic one)
modes_pair() {
    for e in block lanczos; do
        printf 'm\n.model p shell63 (%s eigen=%s)\n.end\n' "$2" "$e" > "$tmp/$1.$e.cir"
        "$MSSPICE" modes "$tmp/$1.$e.cir" -n "$3" -o "$tmp/$1.$e.csv" 2> "$tmp/$1.$e.err" ||
            { bad "$1 eigen=$e: modes failed"; sed 's/^/    /' "$tmp/$1.$e.err" | head -5; return; }
    done
    n=$(awk 'END {print NR - 1}' "$tmp/$1.block.csv")
    [ "$n" -eq "$3" ] || bad "$1: $n modes from eigen=block, not $3"
    r=$(paste -d, "$tmp/$1.block.csv" "$tmp/$1.lanczos.csv" | awk -F, -v k="$5" -v tol="$4" '
        NR == 1 {next}
        {fb[NR - 1] = $2; fl[NR - 1] = $5}
        END {
            ref = fl[k]; worst = 0
            for (i = 1; i < NR; i++) {
                s = fl[i] > ref ? fl[i] : ref
                d = (fb[i] - fl[i]) / s; if (d < 0) d = -d
                if (d > worst) worst = d
            }
            printf "%.3g %s\n", worst, worst <= tol ? "ok" : "bad"
        }')
    case $r in
        *ok) echo "ok: $1: $n modes, frequencies within ${r% *} (tolerance $4)" ;;
        *) bad "$1: eigen=block and eigen=lanczos frequencies differ by ${r% *} (tolerance $4)" ;;
    esac
}
modes_pair microspeaker "ncorr=0" 60 1e-9 1
modes_pair disc "geometry=disc a=20m e=70g nu=0.3 rho=2700 t=0.5m nc=12 nr=16" 40 1e-9 1
modes_pair free-rect "geometry=rect lx=0.2 ly=0.1 nx=24 ny=12 e=70g nu=0.3 rho=2700 t=1m fix=none" 30 1e-6 7

# the shipped deck: Z and SPL, 16 digits
deck=$top/netlists/microspeaker-fea.cir
sed 's/^\(\.model dia shell63 (\)/\1eigen=lanczos /' "$deck" > "$tmp/l.cir"
grep -q 'eigen=lanczos' "$tmp/l.cir" || bad "cannot set eigen= on the model card of $deck"
"$MSSPICE" run "$deck" --no-cache --digits 16 -o "$tmp/zb.csv" 2> "$tmp/zb.err" || bad "the shipped deck failed"
"$MSSPICE" run "$tmp/l.cir" --no-cache --digits 16 -o "$tmp/zl.csv" 2> "$tmp/zl.err" || bad "the deck with eigen=lanczos failed"
if cmp -s "$tmp/zb.csv" "$tmp/zl.csv"; then bad "eigen=block and eigen=lanczos gave identical 16-digit sweeps: one solver ran twice"
elif "$MSSPICE" diff "$tmp/zl.csv" "$tmp/zb.csv" --rtol 1e-7 > "$tmp/diff" 2>&1; then echo "ok: the shipped deck: $(tail -1 "$tmp/diff")"
else bad "the shipped deck: eigen=block and eigen=lanczos differ beyond 1e-7"; sed 's/^/    /' "$tmp/diff" | head -10; fi

# the block solver's Gram-Schmidt shared with a second thread: the same
# bytes on one thread, and within the tolerance of the serial path's
# (MSSPICE_FEA_SERIAL=1: dgemm's sums, the mode count before the factor)
OMP_NUM_THREADS=1 "$MSSPICE" run "$deck" --no-cache --digits 16 -o "$tmp/z1.csv" 2> "$tmp/z1.err" ||
    bad "the shipped deck at OMP_NUM_THREADS=1 failed"
OMP_NUM_THREADS=2 "$MSSPICE" run "$deck" --no-cache --digits 16 -o "$tmp/z2.csv" 2> "$tmp/z2.err" ||
    bad "the shipped deck at OMP_NUM_THREADS=2 failed"
MSSPICE_FEA_SERIAL=1 "$MSSPICE" run "$deck" --no-cache --digits 16 -o "$tmp/zs.csv" 2> "$tmp/zs.err" ||
    bad "the shipped deck with MSSPICE_FEA_SERIAL=1 failed"
if cmp -s "$tmp/z1.csv" "$tmp/zb.csv" && cmp -s "$tmp/z2.csv" "$tmp/zb.csv"; then
    echo "ok: the shipped deck: the same 16 digits at 1, 2 and the default thread count"
else bad "the shipped deck's 16 digits differ between thread counts"; fi
if cmp -s "$tmp/zs.csv" "$tmp/zb.csv"; then bad "MSSPICE_FEA_SERIAL=1 gave the default's 16 digits: one path ran twice"
elif "$MSSPICE" diff "$tmp/zs.csv" "$tmp/zb.csv" --rtol 1e-9 > "$tmp/diff" 2>&1; then
    echo "ok: the shipped deck, MSSPICE_FEA_SERIAL=1 against the default: $(tail -1 "$tmp/diff")"
else bad "the shipped deck: MSSPICE_FEA_SERIAL=1 and the default differ beyond 1e-9"; sed 's/^/    /' "$tmp/diff" | head -10; fi
for n in 1 2; do
    OMP_NUM_THREADS=$n "$MSSPICE" modes "$tmp/microspeaker.block.cir" -n 60 -o "$tmp/m$n.csv" 2> /dev/null ||
        bad "modes at OMP_NUM_THREADS=$n failed"
done
cmp -s "$tmp/m1.csv" "$tmp/m2.csv" && cmp -s "$tmp/m1.csv" "$tmp/microspeaker.block.csv" &&
    echo "ok: microspeaker: the same 60 modes at 1, 2 and the default thread count" ||
    bad "microspeaker: the modes differ between thread counts"

# a word eigen= does not know
printf 'm\n.model p shell63 (ncorr=0 eigen=arnoldi)\n.end\n' > "$tmp/bad.cir"
"$MSSPICE" modes "$tmp/bad.cir" -n 4 > /dev/null 2> "$tmp/bad.err"
st=$?
[ $st -eq 2 ] || bad "eigen=arnoldi: exit $st, want 2"
grep -q 'bad.cir:2:.*eigen.*block.*lanczos' "$tmp/bad.err" || { bad "eigen=arnoldi: no error naming the choices"; cat "$tmp/bad.err"; }
exit $fail
