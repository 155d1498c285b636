#!/bin/sh
# The sound-field studies of docs/radiation.md (bench/field/fieldbench.c):
#   sh bench/field/run.sh [sphere|converge|box|speed|spin|all] [RUNS]
# RUNS: timed runs of the speed study (default 3; the figures are medians).
# Builds the program against the library of the normal build (make first).
set -u
top=$(cd "$(dirname "$0")/../.." && pwd)
. "$top/bench/lib.sh"
[ -f "$top/build/libmsspice.a" ] || die "no build/libmsspice.a: run make first"
scratch
cc=${CC:-cc}
$cc -O2 -std=c11 -D_GNU_SOURCE -fopenmp -o "$tmp/fieldbench" "$top/bench/field/fieldbench.c" "$top/build/libmsspice.a" \
    $(make -s -C "$top" print-ldlibs) || die "fieldbench did not build"
echo "machine: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'); load $(cut -d' ' -f1-3 /proc/loadavg)"
echo
OMP_NUM_THREADS=2 "$tmp/fieldbench" "${1:-all}" "${2:-3}" || die "fieldbench failed"
