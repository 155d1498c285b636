#!/bin/sh
# The FEA's direct method runs as many solver processes as the run has
# threads (-j), whatever OMP_NUM_THREADS says: counted by the failing-malloc
# shim (oom/failmalloc.c), which adds a line to FAILMALLOC_COUNT for every
# process that ends, the parent and each solver (nothing fails without
# FAILMALLOC_AT). The output is the same for any count.
set -eu
MSSPICE=${MSSPICE:-build/msspice}
d=$(dirname "$0")
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
export MSSPICE_CACHE="$t/cache"
# the shim counts allocations through glibc's; the sanitized build's allocator is its own
ldd "$MSSPICE" 2>/dev/null | grep -q libasan && { echo "skip: sanitized build"; echo pass; exit 0; }
cc -O2 -shared -fPIC -o "$t/fm.so" "$d/oom/failmalloc.c"
cp "$d/oom/direct.cir" "$t/direct.cir"   # a disc by the direct method
# $1 OMP_NUM_THREADS, $2 -j: the processes that ended
procs() {
    rm -f "$t/n"
    OMP_NUM_THREADS=$1 FAILMALLOC_COUNT="$t/n" LD_PRELOAD="$t/fm.so" "$MSSPICE" run "$t/direct.cir" --no-cache -j "$2" \
        --digits 17 -o "$t/o$1-$2.csv" 2> "$t/err" || { cat "$t/err"; exit 1; }
    wc -l < "$t/n" | tr -d ' '
}
for c in "4 1 2" "1 2 3" "2 3 4" "4 3 4"; do
    set -- $c
    got=$(procs "$1" "$2")
    [ "$got" -eq "$3" ] || { echo "FAIL: OMP_NUM_THREADS=$1 -j $2: $got processes, want $3 (the run and $2 solvers)"; exit 1; }
    cmp -s "$t/o$1-$2.csv" "$t/o4-1.csv" || { echo "FAIL: OMP_NUM_THREADS=$1 -j $2: the output differs"; exit 1; }
done
echo pass
