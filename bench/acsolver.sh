#!/bin/sh
# Benchmark: the AC solvers side by side, .options acsolver=klu against
# acsolver=mumps, on the decks of bench/run.sh (the 100x100 RC grid and the
# 10,000-section RC ladder, 200 points each) and two larger meshes of the
# same grid, 200x200 (40,000 nodes, 51 points) and 300x300 (90,000 nodes,
# 11 points), on 1 and 2 threads (the ladder on 1: MUMPS's calls are
# serialized, and it is the slower there by far).
#
#   sh bench/acsolver.sh       RUNS=3 timed runs per configuration (default 3)
#   KEEP=DIR sh bench/acsolver.sh   keep decks, outputs and timings in DIR
#
# Checks once per deck that the two solvers print the same values to
# 1e-7 (both are backward stable; their results may differ by the
# condition number times the rounding, some 1e-8 on the 10,000-section
# ladder, whose condition MUMPS's route estimates at 2e8), then times the
# configurations interleaved, the order rotating by round. Medians of wall
# time, CPU time (user + system) and peak RSS, and the load average before
# and after. A benchmark, not a test: it fails only if a run fails.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
MSSPICE=${MSSPICE:-$top/build/msspice}
RUNS=${RUNS:-3}
. "$top/bench/lib.sh"
start

python3 "$top/bench/gen-rcgrid.py" -o "$tmp/grid.cir" || exit 2
python3 "$top/bench/gen-ladder.py" -o "$tmp/ladder.cir" || exit 2
python3 "$top/bench/gen-rcgrid.py" -n 200 -o "$tmp/mesh.cir" || exit 2
python3 "$top/bench/gen-rcgrid.py" -n 300 -o "$tmp/mesh300.cir" || exit 2
sed -i 's/^\.ac .*/.ac dec 10 1 100k/' "$tmp/mesh.cir" || exit 2
sed -i 's/^\.ac .*/.ac dec 2 1 100k/' "$tmp/mesh300.cir" || exit 2
for d in grid ladder mesh mesh300; do
    for s in klu mumps; do
        sed "s/^\.end\$/.options acsolver=$s\n.end/" "$tmp/$d.cir" > "$tmp/$d.$s.cir" || exit 2
    done
done

echo "machine: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //')"
echo "load:    $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min) at the start"
echo "agreement (acsolver=mumps against klu, relative, CSV values):"
for d in grid ladder mesh mesh300; do
    for s in klu mumps; do
        "$MSSPICE" run "$tmp/$d.$s.cir" -o "$tmp/$d.$s.csv" 2> "$tmp/$d.$s.err" || die "$s failed on $d"
    done
    "$MSSPICE" diff "$tmp/$d.mumps.csv" "$tmp/$d.klu.csv" --rtol 1e-7 > "$tmp/diff" 2>&1 ||
        { cat "$tmp/diff"; die "the solvers disagree on $d"; }
    echo "  $d: the same to 1e-7"
done

configs="grid:klu:1 grid:mumps:1 grid:klu:2 grid:mumps:2 ladder:klu:1 ladder:mumps:1
mesh:klu:1 mesh:mumps:1 mesh:klu:2 mesh:mumps:2 mesh300:klu:1 mesh300:mumps:1 mesh300:klu:2 mesh300:mumps:2"
raw=$tmp/times.tsv
printf 'round\tdeck\tsolver\tthreads\twall_s\tcpu_s\trss_kib\n' > "$raw"
r=1
while [ $r -le "$RUNS" ]; do
    for c in $(rotated "$r" $configs); do
        d=${c%%:*}; rest=${c#*:}; s=${rest%%:*}; th=${rest#*:}
        t0=$(date +%s.%N)
        OMP_NUM_THREADS=$th "$TIME" -f '%M %U %S' -o "$tmp/time.out" "$MSSPICE" run "$tmp/$d.$s.cir" \
            -o /dev/null > /dev/null 2>&1 || die "$s (threads $th) failed on $d"
        t1=$(date +%s.%N)
        wall=$(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.3f", b - a}')
        cpu=$(tail -n 1 "$tmp/time.out" | awk '{printf "%.2f", $2 + $3}')
        rss=$(tail -n 1 "$tmp/time.out" | awk '{print $1}')
        printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$r" "$d" "$s" "$th" "$wall" "$cpu" "$rss" >> "$raw"
        printf '  round %s  %-6s %-5s threads %s  wall %8.3f s\n' "$r" "$d" "$s" "$th" "$wall"
    done
    r=$((r + 1))
done
echo "load:    $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min) at the end"
python3 - "$raw" "$RUNS" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1]), delimiter="\t"))
keys = sorted({(r["deck"], r["threads"]) for r in rows})
print(f"medians of {sys.argv[2]} runs; ratio = klu / mumps wall (above 1: MUMPS is faster)")
print("| deck   | threads | klu wall (s) | mumps wall (s) | klu CPU (s) | mumps CPU (s) | klu RSS (MiB) | mumps RSS (MiB) | ratio |")
print("|--------|--------:|-------------:|---------------:|------------:|--------------:|--------------:|----------------:|------:|")
for d, t in keys:
    m = {}
    for s in ("klu", "mumps"):
        sel = [r for r in rows if (r["deck"], r["threads"], r["solver"]) == (d, t, s)]
        m[s] = [statistics.median(float(r[k]) for r in sel) for k in ("wall_s", "cpu_s", "rss_kib")]
    print(f"| {d:6s} | {t:>7s} | {m['klu'][0]:12.3f} | {m['mumps'][0]:14.3f} | {m['klu'][1]:11.2f} | "
          f"{m['mumps'][1]:13.2f} | {m['klu'][2] / 1024:13.1f} | {m['mumps'][2] / 1024:15.1f} | {m['klu'][0] / m['mumps'][0]:5.2f} |")
PY
exit 0
