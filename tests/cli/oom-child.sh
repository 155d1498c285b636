#!/bin/sh
# Out of memory in the FEA's solver processes (the direct method's MUMPS
# children) is the run's out of memory: exit status 3 and "msspice: error:
# out of memory", never a failed solver, also where a dependency ends a
# child itself (gfortran's runtime: "Operating system error: Cannot allocate
# memory" after an ALLOCATE without STAT= fails inside MUMPS; a crash on a
# pointer malloc returned NULL). The failing-malloc shim (oom/failmalloc.c,
# FAILMALLOC_CHILD=1) fails the Nth allocation of each forked child alone:
# every 13th N over the allocations a solver makes, and each of its last 40
# (its last solve and its ends, where MUMPS's error paths run). A run either
# tolerates it (the normal run's output) or ends out of memory.
set -eu
MSSPICE=${MSSPICE:-build/msspice}
d=$(dirname "$0")
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
export MSSPICE_CACHE="$t/cache" OMP_NUM_THREADS=1
ldd "$MSSPICE" 2>/dev/null | grep -q libasan && { echo "skip: sanitized build"; echo pass; exit 0; }
cc -O2 -shared -fPIC -o "$t/fm.so" "$d/oom/failmalloc.c"
cp "$d/oom/direct.cir" "$t/direct.cir"   # a disc by the direct method
"$MSSPICE" run "$t/direct.cir" --no-cache -j 1 -o "$t/ref.csv" 2> /dev/null
# the allocations of one solver process: the largest count a child reports
rm -f "$t/n"
FAILMALLOC_CHILD=1 FAILMALLOC_COUNT="$t/n" LD_PRELOAD="$t/fm.so" "$MSSPICE" run "$t/direct.cir" --no-cache -j 1 \
    -o "$t/o.csv" 2> /dev/null
cmp -s "$t/o.csv" "$t/ref.csv" || { echo "FAIL: the output differs under the shim without a failure"; exit 1; }
total=$(sort -n "$t/n" | tail -1)
n=1 oom=0 runtime=0 tolerated=0 fails=0
while [ "$n" -le "$total" ]; do
    st=0
    FAILMALLOC_CHILD=1 FAILMALLOC_AT=$n LD_PRELOAD="$t/fm.so" timeout 60 "$MSSPICE" run "$t/direct.cir" --no-cache -j 1 \
        -o "$t/o.csv" > /dev/null 2> "$t/err" || st=$?
    if [ $st -eq 0 ] && cmp -s "$t/o.csv" "$t/ref.csv"; then tolerated=$((tolerated + 1))
    elif [ $st -eq 3 ] && grep -q '^msspice: error: out of memory$' "$t/err" && ! grep -q 'direct solver' "$t/err"; then
        oom=$((oom + 1))
        grep -q '^Operating system error: Cannot allocate memory$' "$t/err" && runtime=$((runtime + 1))
    else
        echo "FAIL: a solver's allocation $n of $total failing: exit $st"; tail -3 "$t/err"; fails=1
    fi
    if [ $n -ge $((total - 40)) ]; then n=$((n + 1)); else n=$((n + 13)); fi
done
echo "a solver's $total allocations, every 13th and the last 40 failed: $oom out of memory ($runtime of them ended by gfortran's runtime), $tolerated tolerated"
[ $oom -gt 0 ] || { echo "FAIL: no run reached the out-of-memory exit"; fails=1; }
[ $fails -eq 0 ]
echo pass
