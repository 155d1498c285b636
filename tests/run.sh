#!/bin/sh
# Runs every test: unit tests (C), golden decks against ngspice references,
# .meas decks against ngspice's measures, the bad-input corpus, determinism
# across thread counts; then the same
# again with an AddressSanitizer + UndefinedBehaviorSanitizer build.
# Ends with the summary line "N passed, N failed".
# Usage: sh tests/run.sh [--no-san | --only BUILDDIR]   (--only: that build's suite alone)
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
pass=0
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# FEA results are cached; the tests keep theirs to themselves
export MSSPICE_CACHE="$tmp/cache"

ok()  { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
# Each part of the suite runs at least the number of checks tests/floors
# gives it: a part that silently runs fewer (a test binary not built, a
# script that stops early, a glob that finds nothing) fails. Each part's
# count is printed, beside its floor and its files.
start() { part_n0=$((pass + fail)); part_files=0; }
floor() {   # $1 = label, $2 = part
    n=$((pass + fail - part_n0))
    want=$(sed -n "s/^$2  *\([0-9][0-9]*\)\$/\1/p" tests/floors)
    echo "${1:+$1 }$2: $n checks from $part_files files (floor ${want:-none})"
    if [ -z "$want" ]; then bad "$1 tests/floors has no line for '$2'"
    elif [ "$n" -lt "$want" ]; then bad "$1 $2: $n checks ran, fewer than the $want of tests/floors"; fi
}

suite() {   # $1 = binary dir, $2 = label
    bin="$1/msspice"
    label=$2
    # unit tests: each prints "ok ID" / "FAIL ID: why" lines
    start
    # every test of tests/unit built (a build without any, such as make
    # MPI=1's, run alone by --only, says so and runs the rest)
    if [ -d "$1/tests/unit" ] || [ "$unit_required" = 1 ]; then
        for src in tests/unit/*.c; do
            t=$1/tests/unit/$(basename "$src" .c)
            [ -x "$t" ] || bad "$label $t: not built (make BUILD=$1 unit-tests)"
        done
    else echo "note: no unit tests in $1 (make BUILD=$1 unit-tests builds them)"; fi
    for t in "$1"/tests/unit/*; do
        [ -x "$t" ] || continue
        part_files=$((part_files + 1))
        "$t" > "$tmp/unit.out" 2>&1
        st=$?
        n_ok=$(grep -c '^ok ' "$tmp/unit.out")
        pass=$((pass + n_ok))
        grep '^FAIL ' "$tmp/unit.out" | while read -r l; do echo "$label $l"; done
        n_bad=$(grep -c '^FAIL ' "$tmp/unit.out")
        fail=$((fail + n_bad))
        if [ $st -ne 0 ] && [ "$n_bad" -eq 0 ]; then bad "$label $(basename "$t") exited $st"; sed 's/^/    /' "$tmp/unit.out" | tail -20
        elif [ "$n_ok" -eq 0 ] && [ "$n_bad" -eq 0 ]; then bad "$label $(basename "$t") ran no check"; fi
    done
    [ -d "$1/tests/unit" ] || [ "$unit_required" = 1 ] && floor "$label" unit
    # golden decks vs ngspice references
    start
    for deck in tests/golden/*.cir; do
        ref=${deck%.cir}.ref.csv
        shared=$(sed -n 's/^\* reference: *//p' "$deck")
        [ -n "$shared" ] && ref=tests/golden/$shared
        part_files=$((part_files + 1))
        [ -f "$ref" ] || { bad "$label $deck: no reference"; continue; }
        if "$bin" run "$deck" --digits 16 -o "$tmp/out.csv" 2> "$tmp/err" &&
           "$bin" diff "$tmp/out.csv" "$ref" --rtol 1e-9 --atol 1e-15 > "$tmp/diff" 2>&1; then ok
        else bad "$label $deck"; cat "$tmp/err" "$tmp/diff" | sed 's/^/    /' | head -20; fi
    done
    floor "$label" golden
    # bad input: the exact diagnostics; exit status 2 and nothing on standard
    # output where they hold an error, else (warnings, notes) a run that completes
    start
    for deck in tests/errors/*.cir; do
        exp=${deck%.cir}.expected
        part_files=$((part_files + 1))
        want=0; grep -q ': error: ' "$exp" && want=2
        "$bin" run "$deck" > "$tmp/out" 2> "$tmp/err"
        st=$?
        if [ $st -eq $want ] && { [ $want -eq 0 ] || [ ! -s "$tmp/out" ]; } && cmp -s "$tmp/err" "$exp"; then ok
        else bad "$label $deck (exit $st, want $want)"; diff "$exp" "$tmp/err" | sed 's/^/    /' | head -20; fi
    done
    floor "$label" errors
    # .meas against ngspice 39's own results
    start
    for deck in tests/meas/*.cir; do
        part_files=$((part_files + 1))
        if MSSPICE="$bin" python3 tests/meas/check.py "$deck" > "$tmp/meas" 2>&1; then ok
        else bad "$label $deck"; sed 's/^/    /' "$tmp/meas" | tail -20; fi
    done
    floor "$label" meas
    # output identical for any thread count (a study deck that takes minutes
    # says so in a comment line "* determinism test: skip"; tests/cli/step.sh
    # covers stepped FEA decks): blocks of 4 points, so that a short sweep
    # is several blocks and the second thread has work, and the blocks the
    # command takes when MSSPICE_BLOCK is not set; every run succeeds
    start
    for deck in netlists/*.cir tests/golden/0[0-9]*.cir; do
        [ -f "$deck" ] || continue
        grep -q '^\* determinism test: skip' "$deck" && continue
        part_files=$((part_files + 1))
        OMP_NUM_THREADS=1 MSSPICE_BLOCK=4 "$bin" run "$deck" --no-cache > "$tmp/t1" 2> "$tmp/e1"
        s1=$?
        OMP_NUM_THREADS=2 MSSPICE_BLOCK=4 "$bin" run "$deck" --no-cache > "$tmp/t2" 2>/dev/null
        s2=$?
        OMP_NUM_THREADS=2 env -u MSSPICE_BLOCK "$bin" run "$deck" --no-cache > "$tmp/t3" 2>/dev/null
        s3=$?
        if [ $s1 -ne 0 ] || [ $s2 -ne 0 ] || [ $s3 -ne 0 ]; then
            bad "$label determinism $deck: exit $s1, $s2, $s3 (1 thread, 2 threads, 2 threads in the default blocks)"
            sed 's/^/    /' "$tmp/e1" | head -5
        elif ! [ -s "$tmp/t1" ]; then bad "$label determinism $deck: no output"
        elif ! cmp -s "$tmp/t1" "$tmp/t2"; then bad "$label determinism $deck: 1 and 2 threads differ"
        elif ! cmp -s "$tmp/t1" "$tmp/t3"; then bad "$label determinism $deck: blocks of 4 points and the default blocks differ"
        else ok; fi
        # a correct deck runs without warnings (unless it tests them: "* warnings: expected")
        if grep -q ': warning: ' "$tmp/e1" && ! grep -q '^\* warnings: expected' "$deck"; then
            bad "$label warnings from $deck"; sed 's/^/    /' "$tmp/e1" | head -5
        else ok; fi
    done
    floor "$label" determinism
    # physics: elements and loudspeaker figures against closed forms and published tables
    start
    for t in tests/physics/[a-z]*.py; do
        [ "$(basename "$t")" = msrun.py ] && continue
        part_files=$((part_files + 1))
        # each check counts (a script's last line "N checks, M failed", tests/physics/msrun.py); a
        # script that ends without that line (one that stopped early, even with status 0) fails
        MSSPICE="$bin" python3 "$t" > "$tmp/phys" 2>&1
        st=$?
        counts=$(tail -1 "$tmp/phys" | sed -n 's/^\([0-9][0-9]*\) checks, \([0-9][0-9]*\) failed$/\1 \2/p')
        if [ -n "$counts" ]; then
            nchk=${counts% *}; nbad=${counts#* }
            pass=$((pass + nchk - nbad)); fail=$((fail + nbad))
            if [ "$nbad" -gt 0 ] || [ $st -ne 0 ]; then
                [ "$nbad" -gt 0 ] || fail=$((fail + 1))
                echo "FAIL: $label $t ($nbad of $nchk checks)"; grep '^FAIL' "$tmp/phys" | sed 's/^/    /' | head -20
            fi
        else bad "$label $t: exit $st without its last line 'N checks, M failed'"; sed 's/^/    /' "$tmp/phys" | tail -20; fi
    done
    floor "$label" physics
    # scripted checks (diff tool, raw output, closed forms through the CLI)
    start
    for t in tests/cli/*.sh; do
        [ -f "$t" ] || continue
        part_files=$((part_files + 1))
        if MSSPICE="$bin" sh "$t" > "$tmp/cli" 2>&1; then ok; else bad "$label $t"; sed 's/^/    /' "$tmp/cli" | tail -20; fi
    done
    floor "$label" cli
}

unit_required=1
if [ "${1:-}" = "--only" ]; then
    unit_required=0
    suite "$2" ""
    echo "$pass passed, $fail failed"
    [ $fail -eq 0 ]
    exit
fi
# A suite in the background, with scratch files and an FEA cache of its
# own: its output in $1.out, its counts in $1.count.
background() {   # $1 = name, then the suite's arguments
    name=$1; shift
    (
        tmp="$tmp/$name"; mkdir -p "$tmp"; export MSSPICE_CACHE="$tmp/cache"
        pass=0; fail=0
        suite "$@" > "$tmp.out" 2>&1
        echo "$pass $fail" > "$tmp.count"
    ) &
}
collect() {   # $1 = name
    cat "$tmp/$1.out"
    read -r p f < "$tmp/$1.count" || { p=0; f=1; echo "FAIL: the $1 suite did not finish"; }
    pass=$((pass + p)); fail=$((fail + f))
}

if [ "${1:-}" = "--no-san" ]; then
    suite build ""
else
    # the sanitizer build first, then both suites side by side: on two cores
    # the normal one runs while the slower sanitized one does
    echo "sanitizer build (ASan + UBSan)..."
    if make -s -j2 BUILD=build-san CFLAGS="-O1 -g -fno-omit-frame-pointer" \
            SAN="-fsanitize=address,undefined -fno-sanitize-recover=all" build-san/msspice unit-tests api > "$tmp/make" 2>&1; then
        export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1   # no effect on the normal build
        background normal build ""
        background san build-san "[san]"
        wait
        collect normal
        collect san
    else
        suite build ""
        bad "sanitizer build"; tail -20 "$tmp/make"
    fi
fi
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
