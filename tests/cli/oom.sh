#!/bin/sh
# Out of memory at any allocation is a clean error, never a crash or a
# hang. A preloaded shim (oom/failmalloc.c) fails the Nth allocation of a
# run: of a stepped lumped sweep for every other N, of an FEA run (modal
# and direct, a fresh cache written each time, two threads) for every 8th,
# over all their allocations. Each run must either end with exit status 1-3 and
# an "error:" message (3 and "out of memory" where the process gives up),
# or tolerate the failure and write exactly the output of a normal run.
# The runtime libraries end the process themselves when their own
# allocations fail: gfortran's at load time (ARPACK's), "Operating system
# error: Cannot allocate memory", and libgomp's at thread start, "libgomp:
# Out of memory" or "Thread creation failed": both exit with status 1 and a
# message, and count apart; so does the C++ runtime's abort on std::bad_alloc
# in a library's static constructor, while the program loads (pagmo's).
# Under AddressSanitizer, which owns malloc, allocations above a size fail
# instead (allocator_may_return_null with max_allocation_size_mb).
set -eu
MSSPICE=${MSSPICE:-build/msspice}
d=$(dirname "$0")/oom
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
export OMP_NUM_THREADS=2 MSSPICE_CACHE="$t/cache"

if ldd "$MSSPICE" 2>/dev/null | grep -q libasan; then
    deck=netlists/microspeaker-fea.cir
    for mb in 1 2; do   # the largest allocations of this run are 2-4 MB
        st=0
        ASAN_OPTIONS=allocator_may_return_null=1:max_allocation_size_mb=$mb \
            "$MSSPICE" run $deck --no-cache -o "$t/o.csv" 2> "$t/err" || st=$?
        if [ $st -ne 3 ] || ! grep -q '^msspice: error: out of memory$' "$t/err" || grep -q 'ERROR: [A-Za-z]*Sanitizer\|runtime error:' "$t/err"; then
            echo "FAIL: allocations above $mb MB failing: exit $st"; tail -5 "$t/err"; exit 1
        fi
    done
    echo pass
    exit 0
fi

cc -O2 -shared -fPIC -o "$t/fm.so" "$d/failmalloc.c"
# the allocations made while the program loads (the libraries' static constructors): those of a bare --version
FAILMALLOC_COUNT="$t/n0" LD_PRELOAD="$t/fm.so" "$MSSPICE" --version > /dev/null
atload=$(sort -n "$t/n0" | tail -1)
fails=0
# $1 deck, $2 first N, $3 stride, then the run's options
sweep() {
    deck=$1 first=$2 stride=$3; shift 3
    rm -rf "$t/cache"
    "$MSSPICE" run "$deck" "$@" -o "$t/ref.csv" 2> /dev/null
    rm -rf "$t/cache"
    rm -f "$t/n"
    FAILMALLOC_COUNT="$t/n" LD_PRELOAD="$t/fm.so" "$MSSPICE" run "$deck" "$@" -o "$t/o.csv" 2> /dev/null
    cmp -s "$t/o.csv" "$t/ref.csv" || { echo "FAIL: $deck differs under the shim without a failure"; fails=1; }
    total=$(sort -n "$t/n" | tail -1)   # the furthest any process counted
    n=$first clean=0 oom=0 tolerated=0 runtime=0
    while [ $n -le $total ]; do
        rm -rf "$t/cache" "$t/o.csv"
        st=0
        FAILMALLOC_AT=$n LD_PRELOAD="$t/fm.so" timeout 60 "$MSSPICE" run "$deck" "$@" -o "$t/o.csv" \
            > "$t/out" 2> "$t/err" || st=$?
        if [ $st -eq 0 ] && cmp -s "$t/o.csv" "$t/ref.csv"; then
            tolerated=$((tolerated + 1))
        elif [ $st -ge 1 ] && [ $st -le 3 ] && grep -q '^msspice: error: \|^[^ ]*:[0-9]*:[0-9]*: error: ' "$t/err"; then
            clean=$((clean + 1))
            if [ $st -eq 3 ]; then
                oom=$((oom + 1))
                grep -q '^msspice: error: out of memory$' "$t/err" || { echo "FAIL: $deck, allocation $n: exit 3 without the message"; fails=1; }
            fi
        elif [ $st -eq 1 ] && grep -q '^Operating system error: Cannot allocate memory$\|^libgomp: Out of memory\|^libgomp: Thread creation failed' "$t/err"; then
            runtime=$((runtime + 1))
        elif [ $st -eq 134 ] && [ $n -le $atload ] &&
             grep -q "^terminate called after throwing an instance of 'std::bad_alloc'$" "$t/err"; then
            runtime=$((runtime + 1))   # the C++ runtime's static constructors (pagmo's, Boost's, TBB's), before main
        else
            echo "FAIL: $deck, allocation $n of $total failing: exit $st"; tail -3 "$t/err"; fails=1
        fi
        n=$((n + stride))
    done
    echo "$deck: $total allocations; failed from $first every $stride: $clean clean errors ($oom out of memory), $runtime by a runtime library, $tolerated tolerated"
    [ $oom -gt 0 ] || { echo "FAIL: $deck: no run reached the out-of-memory exit"; fails=1; }
}
sweep "$d/vented.cir" 1 2
sweep "$d/fea.cir" 1 8
[ $fails -eq 0 ]
echo pass
