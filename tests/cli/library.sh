#!/bin/sh
# The C library as installed by make install PREFIX=...: msspice.h,
# libmsspice.so.0 (its soname; nm -D lists msspice_ symbols alone),
# libmsspice.a and msspice.pc. docs/example.c, built through pkg-config
# against it, gives the doubles of msspice run --digits 17 (sweep and
# measures) on a stepped lumped deck with .meas lines, a .meas deck, an
# FEA deck, an .optimize deck (its start and optimum) and overrides; a bad deck gives msspice run's messages and a
# status. library/host.c runs one deck on four threads at once (the same
# bits as one thread) and, under the failing-malloc shim (oom/failmalloc.c),
# goes on after a call that ran out of memory: the call returns its status
# and the next runs are whole (a lumped stepped deck, and a body's radiators). In the sanitized pass the library is the
# sanitized build (the shim is ASan's own allocation limit there).
set -eu
MSSPICE=${MSSPICE:-build/msspice}
bdir=$(dirname "$MSSPICE")
d=$(dirname "$0")
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
export MSSPICE_CACHE="$t/cache" OMP_NUM_THREADS=2
san=""
ldd "$MSSPICE" 2>/dev/null | grep -q libasan && san="-fsanitize=address,undefined -fno-sanitize-recover=all"
make -s install PREFIX="$t/p" BUILD="$bdir" SAN="$san" -o "$bdir/msspice" > "$t/log" 2>&1 || { cat "$t/log"; exit 1; }
P=$t/p
[ -f "$P/include/msspice.h" ] && [ -f "$P/lib/libmsspice.a" ] && [ -f "$P/man/man3/msspice.3" -o -f "$P/share/man/man3/msspice.3" ]
readelf -d "$P/lib/libmsspice.so.0" | grep -q 'SONAME.*\[libmsspice\.so\.0\]' || { echo "FAIL: soname"; exit 1; }
other=$(nm -D --defined-only "$P/lib/libmsspice.so.0" | awk '{print $NF}' | grep -v '^msspice_' || true)
[ -z "$other" ] || { echo "FAIL: the shared library exports more than msspice_:"; echo "$other" | head; exit 1; }
nm -D --defined-only "$P/lib/libmsspice.so.0" | grep -q ' T msspice_run$'
export PKG_CONFIG_PATH="$P/lib/pkgconfig"
[ "$(pkg-config --modversion msspice)" = "$("$MSSPICE" --version | sed 's/^msspice //')" ]
libdir=$(pkg-config --variable=libdir msspice)
cc -std=c11 -Wall -Werror $san -o "$t/example" docs/example.c $(pkg-config --cflags --libs msspice) -Wl,-rpath,"$libdir" -lm
cc -std=c11 -Wall -Werror $san -o "$t/host" "$d/library/host.c" $(pkg-config --cflags --libs msspice) -Wl,-rpath,"$libdir" -lpthread

# $1 deck, then NAME=VALUE overrides
compare() {
    deck=$1; shift
    defs=""; for o in "$@"; do defs="$defs -D $o"; done
    "$MSSPICE" run "$deck" --digits 17 $defs -o "$t/ref.csv" --meas "$t/refm.csv" 2> "$t/referr" || true
    "$t/example" "$deck" "$t/m.csv" "$@" > "$t/o.csv" 2> "$t/err" || { echo "FAIL: example on $deck"; cat "$t/err"; exit 1; }
    /usr/bin/python3 "$d/library/same.py" "$t/o.csv" "$t/ref.csv" > /dev/null || { echo "FAIL: $deck: sweep"; exit 1; }
    /usr/bin/python3 "$d/library/same.py" "$t/m.csv" "$t/refm.csv" > /dev/null || { echo "FAIL: $deck: measures"; exit 1; }
    grep -v '^msspice: warning: --meas: the deck has no .meas lines' "$t/referr" > "$t/referr2" || true
    cmp -s "$t/err" "$t/referr2" || { echo "FAIL: $deck: diagnostics differ from msspice run's"; diff "$t/err" "$t/referr2" | head; exit 1; }
}
compare netlists/closed-box-step.cir
compare netlists/closed-box-step.cir mms=1.5e-4 RE=6.5
compare tests/meas/003-two-peaks.cir
compare "$d/oom/fea.cir"
compare netlists/microspeaker-vented-opt.cir

# a bad deck: msspice run's messages, a status, and the example's own line
printf 'bad\nR1 1 0 {1/0}\nV1 1 0 AC 1\n.ac dec 2 1 10\n.end\n' > "$t/bad.cir"
st=0; "$MSSPICE" run "$t/bad.cir" > /dev/null 2> "$t/referr" || st=$?
[ $st -eq 2 ]
st=0; "$t/example" "$t/bad.cir" "$t/m.csv" > /dev/null 2> "$t/err" || st=$?
[ $st -eq 1 ] || { echo "FAIL: bad deck: example exit $st"; exit 1; }
{ cat "$t/referr"; echo "msspice_run: error in the input"; } | cmp -s - "$t/err" || { echo "FAIL: bad deck's diagnostics"; cat "$t/err"; exit 1; }
st=0; "$t/example" "$t/missing.cir" "$t/m.csv" > /dev/null 2> "$t/err" || st=$?
grep -q "^msspice_run: a file could not be read$" "$t/err" || { echo "FAIL: missing deck"; cat "$t/err"; exit 1; }

# one deck on four threads at once
"$t/host" netlists/closed-box-step.cir "$t/h1" 1 > /dev/null
"$t/host" netlists/closed-box-step.cir "$t/h4" 4 > "$t/hout" || { cat "$t/hout"; exit 1; }
cmp -s "$t/h1" "$t/h4"
"$t/host" "$d/oom/fea.cir" "$t/f4" 4 > "$t/hout" || { cat "$t/hout"; exit 1; }

# out of memory inside a library call: its status, and the host goes on
if [ -n "$san" ]; then
    st=0
    ASAN_OPTIONS=allocator_may_return_null=1:max_allocation_size_mb=1:detect_leaks=1 \
        "$t/host" netlists/microspeaker-fea.cir "$t/o" 0 > "$t/hout" 2> "$t/err" || st=$?
    [ $st -eq 0 ] && grep -q "^open 0 run 3$" "$t/hout" || { echo "FAIL: sanitized: a call out of memory"; cat "$t/hout"; tail "$t/err"; exit 1; }
    echo pass
    exit 0
fi
cc -O2 -shared -fPIC -o "$t/fm.so" "$d/oom/failmalloc.c"
# $1 deck, $2 the step between failing allocations
oomloop() {
    deck=$1 step=$2
    "$t/host" "$deck" "$t/ref" 1 > /dev/null
    rm -f "$t/n"
    FAILMALLOC_COUNT="$t/n" LD_PRELOAD="$t/fm.so" "$t/host" "$deck" "$t/o" 1 > /dev/null
    total=$(sort -n "$t/n" | tail -1)
    n=1 oom=0 other=0 runtime=0
    while [ $n -le "$total" ]; do
        st=0
        FAILMALLOC_AT=$n LD_PRELOAD="$t/fm.so" timeout 60 "$t/host" "$deck" "$t/o" 1 > "$t/hout" 2> "$t/err" || st=$?
        if [ $st -eq 0 ] && cmp -s "$t/o" "$t/ref"; then
            if grep -q ' 3$' "$t/hout"; then oom=$((oom + 1)); else other=$((other + 1)); fi
        elif [ $st -eq 1 ] && grep -q '^libgomp: Out of memory\|^libgomp: Thread creation failed\|^Operating system error: Cannot allocate memory$' "$t/err"; then
            runtime=$((runtime + 1))
        elif [ $st -eq 134 ] && grep -q "^terminate called after throwing an instance of 'std::bad_alloc'$" "$t/err" &&
             ! grep -q . "$t/hout"; then
            # the C++ runtime's static constructors (pagmo's, Boost's, TBB's), before the host's main: the
            # shim's first few dozen allocations; inside a call the pagmo shim catches std::bad_alloc
            runtime=$((runtime + 1))
        else
            echo "FAIL: $deck: allocation $n of $total failing: exit $st"; cat "$t/hout"; tail -3 "$t/err"; exit 1
        fi
        grep -q 'no message' "$t/hout" && { echo "FAIL: $deck: allocation $n: out of memory without its message"; exit 1; }
        n=$((n + step))
    done
    echo "$deck: $total allocations, one in $step failing: $oom calls out of memory, $other other statuses or tolerated, $runtime ended by a runtime library"
    [ $oom -gt 0 ]
}
oomloop "$d/oom/vented.cir" 3
# a body's radiators (the sphere's series, a box by the BEM: its mesh levels under the model's lock)
oomloop "$d/oom/body.cir" 14
echo pass
