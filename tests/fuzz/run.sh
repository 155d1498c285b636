#!/bin/sh
# Builds the libFuzzer harnesses (clang, ASan + UBSan) in build-fuzz/ and
# runs each for a bounded time on a seed corpus from tests/ (netlists,
# CSV tables, Gmsh meshes, driver files). Prints executions and coverage per harness and
# fails if any run finds a crash (the input is kept in build-fuzz/crashes/).
# Usage: sh tests/fuzz/run.sh [SECONDS [HARNESS...]]   (default 60 each; netlist csv gmsh driverfile)
set -eu
cd "$(dirname "$0")/../.."
secs=${1:-60}
[ $# -gt 0 ] && shift
harnesses=${*:-netlist csv gmsh driverfile}
b=build-fuzz
san="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all"
make -s BUILD=$b CC=clang CFLAGS="-O1 -g" SAN="$san" $b/libmsspice.a
libs=$(make -s print-ldlibs)   # the build's own link line
mkdir -p $b/crashes
status=0
for h in $harnesses; do
    # linked by the C++ driver: the library holds a C++ file (the pagmo shim), whose sanitizer runtime is C++'s
    clang -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fopenmp -I/usr/include/suitesparse \
        -c -o $b/fuzz_$h.o tests/fuzz/fuzz_$h.c
    clang++ -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fopenmp -o $b/fuzz_$h $b/fuzz_$h.o \
        $b/libmsspice.a $libs
    c=$b/corpus/$h
    mkdir -p "$c"
    case $h in
    netlist) cp tests/golden/*.cir tests/errors/*.cir netlists/*.cir tests/meas/*.cir "$c"/ 2>/dev/null || true; dict=-dict=tests/fuzz/netlist.dict ;;
    csv) cp tests/golden/*.ref.csv "$c"/; dict= ;;
    gmsh) cp tests/errors/inc/*.msh "$c"/; dict= ;;
    driverfile)   # the first byte picks the extension: 0 .txt, 1 .wdr
        for f in tests/fuzz/seeds/driverfile/*; do
            { case $f in *.wdr) printf '\001' ;; *) printf '\000' ;; esac; cat "$f"; } > "$c/$(basename "$f")"
        done
        dict= ;;
    esac
    # -rss_limit_mb: a netlist may ask for a large sweep; that is a limit of the run, not a crash
    if ASAN_OPTIONS=detect_leaks=1 $b/fuzz_$h -seed=1 -max_total_time="$secs" -max_len=65536 -rss_limit_mb=4096 -timeout=20 \
            -artifact_prefix=$b/crashes/$h- $dict "$c" > $b/fuzz_$h.log 2>&1; then
        echo "fuzz $h: $(grep '^Done' $b/fuzz_$h.log | tail -1), $(grep -o 'cov: [0-9]* ft: [0-9]*' $b/fuzz_$h.log | tail -1), no crash"
    else
        status=1
        echo "fuzz $h: FAILED"; grep -E 'ERROR|SUMMARY|artifact' $b/fuzz_$h.log | head -10
    fi
done
exit $status
