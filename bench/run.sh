#!/bin/sh
# Benchmark: msspice against ngspice on two generated AC decks of 10,000
# nodes each (a 100x100 RC grid and a 10,000-section RC ladder), 200
# frequency points apiece. msspice runs as the deck is (.options
# acsolver=auto: the reduced basis on the grid, KLU on the ladder) and, as
# "msspice-klu", with .options acsolver=klu added (KLU point by point).
#
#   sh bench/run.sh            (or: make bench)
#   RUNS=3 sh bench/run.sh     timed runs per program and deck (default 5)
#   KEEP=DIR sh bench/run.sh   keep the decks, outputs and raw timings in DIR
#   FLOOR=1 sh bench/run.sh    also build and run bench/klu_floor.c (the bare
#                              KLU and UMFPACK cost on the grid matrix, 1 thread)
#   MUMPS=1 sh bench/run.sh    also time msspice with .options acsolver=mumps
#                              (program "mumps"; bench/acsolver.sh compares the
#                              two solvers on larger meshes too)
#
# First checks once that msspice and ngspice print the same values on each
# deck, then times every program on every deck RUNS times, interleaved (one
# round runs each configuration once, the order rotating from round to round)
# so that machine noise falls on all of them alike. The figures are medians:
# wall time, CPU time and peak RSS (from /usr/bin/time). msspice runs with
# OMP_NUM_THREADS=2 and =1, in both solver settings; ngspice runs as installed, its output to
# /dev/null. A benchmark, not a test: it fails only if a program fails or the
# values disagree, never on speed.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
MSSPICE=${MSSPICE:-$top/build/msspice}
NGSPICE=${NGSPICE:-ngspice}
RUNS=${RUNS:-5}

. "$top/bench/lib.sh"
need "$NGSPICE" ngspice
need python3 python3
start

decks="grid ladder"
python3 "$top/bench/gen-rcgrid.py" -o "$tmp/grid.cir" || exit 2
python3 "$top/bench/gen-ladder.py" -o "$tmp/ladder.cir" || exit 2
for d in $decks; do sed 's/^\.ac /.options acsolver=klu\n.ac /' "$tmp/$d.cir" > "$tmp/$d.klu.cir" || exit 2; done
for d in $decks; do
    sed 's/^\.end$/.options acsolver=mumps\n.end/' "$tmp/$d.cir" > "$tmp/$d.mumps.cir" || exit 2
done

echo "msspice: $msspice_src"
echo "ngspice: $("$NGSPICE" -v 2>/dev/null | grep -m1 -o 'ngspice-[0-9][0-9.]*')"
echo "machine: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'), $(awk '/MemTotal/ {printf "%.1f GiB", $2 / 1048576}' /proc/meminfo)"
echo "load:    $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min) at the start"
echo "decks:   $tmp/grid.cir (100x100 RC grid), $tmp/ladder.cir (10,000-section RC ladder); $RUNS timed runs each"
echo

# --- agreement, once per deck ------------------------------------------------
echo "agreement (msspice CSV against ngspice's .print tables):"
for d in $decks; do
    "$MSSPICE" run "$tmp/$d.cir" -o "$tmp/$d.ms.csv" 2> "$tmp/$d.ms.err" ||
        { cat "$tmp/$d.ms.err" >&2; die "msspice failed on $d"; }
    "$NGSPICE" -b "$tmp/$d.cir" > "$tmp/$d.ng.txt" 2> "$tmp/$d.ng.err" ||
        { tail -5 "$tmp/$d.ng.err" >&2; die "ngspice failed on $d"; }
    echo " $d:"
    python3 "$top/bench/compare.py" "$tmp/$d.ms.csv" "$tmp/$d.ng.txt" --rtol 1e-5 ||
        die "msspice and ngspice disagree on $d (outputs kept in $tmp if KEEP is set)"
    "$MSSPICE" run "$tmp/$d.klu.cir" -o "$tmp/$d.klu.csv" 2> "$tmp/$d.klu.err" ||
        { cat "$tmp/$d.klu.err" >&2; die "msspice (acsolver=klu) failed on $d"; }
    echo " $d, msspice-klu:"
    python3 "$top/bench/compare.py" "$tmp/$d.klu.csv" "$tmp/$d.ng.txt" --rtol 1e-5 ||
        die "msspice (acsolver=klu) and ngspice disagree on $d"
done
echo

# --- timing --------------------------------------------------------------------
# One configuration: "PROG THREADS"; ngspice's thread count is "-".
configs="ngspice:- msspice:2 msspice:1 msspice-klu:2 msspice-klu:1"
[ "${MUMPS:-0}" = 1 ] && configs="$configs mumps:2 mumps:1"
raw=$tmp/times.tsv
printf 'round\tdeck\tprogram\tthreads\twall_s\tcpu_s\tpeak_rss_kib\n' > "$raw"

now() { date +%s.%N; }

run_one() {   # $1 round, $2 deck, $3 program, $4 threads
    t0=$(now)
    if [ "$3" = ngspice ]; then
        "$TIME" -f '%e %M %U %S' -o "$tmp/time.out" "$NGSPICE" -b "$tmp/$2.cir" > /dev/null 2>&1
    else
        deck=$tmp/$2.cir
        [ "$3" = msspice-klu ] && deck=$tmp/$2.klu.cir
        [ "$3" = mumps ] && deck=$tmp/$2.mumps.cir
        OMP_NUM_THREADS=$4 "$TIME" -f '%e %M %U %S' -o "$tmp/time.out" \
            "$MSSPICE" run "$deck" -o "$tmp/$2.timed.csv" > /dev/null 2>&1
    fi
    st=$?
    t1=$(now)
    [ $st -eq 0 ] || die "$3 (threads $4) failed on $2 in round $1"
    # wall time from the nanosecond clock (time's %e has 10 ms steps); peak
    # RSS (%M) and CPU time, user + system (%U + %S), from time
    rss=$(tail -n 1 "$tmp/time.out" | awk '{print $2}')
    cpu=$(tail -n 1 "$tmp/time.out" | awk '{printf "%.2f", $3 + $4}')
    wall=$(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.4f", b - a}')
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$1" "$2" "$3" "$4" "$wall" "$cpu" "$rss" >> "$raw"
    printf '  round %s  %-6s  %-11s threads %s  wall %8.3f s  cpu %7.2f s  %7s KiB\n' "$1" "$2" "$3" "$4" "$wall" "$cpu" "$rss"
}

echo "timed runs:"
r=1
while [ $r -le "$RUNS" ]; do
    for d in $decks; do
        for c in $(rotated "$r" $configs); do run_one "$r" "$d" "${c%%:*}" "${c##*:}"; done
    done
    r=$((r + 1))
done
echo

echo "load:    $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min) at the end"
echo

# --- summary -----------------------------------------------------------------
python3 - "$raw" "$RUNS" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1]), delimiter="\t"))
runs = sys.argv[2]
med = {}
for key in {(r["deck"], r["program"], r["threads"]) for r in rows}:
    sel = [r for r in rows if (r["deck"], r["program"], r["threads"]) == key]
    med[key] = (statistics.median(float(r["wall_s"]) for r in sel),
                statistics.median(float(r["cpu_s"]) for r in sel),
                statistics.median(int(r["peak_rss_kib"]) for r in sel) / 1024.0,
                min(float(r["wall_s"]) for r in sel), max(float(r["wall_s"]) for r in sel))
print(f"medians of {runs} runs; ratio = ngspice / msspice (above 1: msspice is faster or smaller);")
print("CPU = user + system time, less disturbed than wall time by other load on the machine")
print()
print("| deck   | program     | threads | wall (s) | wall min-max (s) | CPU (s) | peak RSS (MiB) | wall ratio | RSS ratio |")
print("|--------|-------------|---------|---------:|-----------------:|--------:|---------------:|-----------:|----------:|")
for deck in ("grid", "ladder"):
    ng = med[(deck, "ngspice", "-")]
    print(f"| {deck:6s} | ngspice     | -       | {ng[0]:8.3f} | {ng[3]:7.3f}-{ng[4]:<8.3f} | {ng[1]:7.2f} | {ng[2]:14.1f} |            |           |")
    for prog in ("msspice", "msspice-klu", "mumps"):
        for t in ("2", "1"):
            if (deck, prog, t) not in med: continue
            ms = med[(deck, prog, t)]
            print(f"| {deck:6s} | {prog:11s} | {t:7s} | {ms[0]:8.3f} | {ms[3]:7.3f}-{ms[4]:<8.3f} | {ms[1]:7.2f} | "
                  f"{ms[2]:14.1f} | {ng[0] / ms[0]:9.2f}x | {ng[2] / ms[2]:8.2f}x |")
print()
print("targets (median wall time and peak RSS, each judged at both thread counts):")
def verdict(ok): return "met" if ok else "NOT met"
for t in ("2", "1"):
    g = med[("grid", "ngspice", "-")][0] / med[("grid", "msspice", t)][0]
    l = med[("ladder", "ngspice", "-")][0] / med[("ladder", "msspice", t)][0]
    mem = all(med[(d, "msspice", t)][2] <= med[(d, "ngspice", "-")][2] for d in ("grid", "ladder"))
    print(f"  threads {t}: grid >= 20x faster: {g:.2f}x, {verdict(g >= 20)}; "
          f"ladder no slower: {l:.2f}x, {verdict(l >= 1)}; "
          f"peak RSS no higher on both decks: {verdict(mem)}")
PY
[ -n "${KEEP:-}" ] && echo "raw timings: $raw"

# --- solver floor (optional) -------------------------------------------------
if [ "${FLOOR:-0}" = 1 ]; then
    echo
    echo "solver floor on the grid matrix (bench/klu_floor.c, one thread):"
    ${CC:-cc} -O2 -std=c11 -I/usr/include/suitesparse -o "$tmp/klu_floor" "$top/bench/klu_floor.c" \
        -lklu -lumfpack -lamd -lcolamd -lbtf -lsuitesparseconfig -lm || die "klu_floor did not build"
    OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 "$tmp/klu_floor" -r "$RUNS" || die "klu_floor failed"
fi
exit 0
