#!/bin/sh
# Benchmark: msspice's .step against an ngspice .control loop, on the vented
# microspeaker of netlists/microspeaker-vented.cir with the box volume of its
# "orig" instance stepped over 1,000 values, 200 frequency points each
# (200,000 points; 1,000 x 200 rows of |Z| and SPL of both instances).
#
#   sh bench/step/run.sh           builds nothing: uses build/msspice (run make first)
#   RUNS=3 sh bench/step/run.sh    timed rounds (default 5)
#   KEEP=DIR sh bench/step/run.sh  keep the decks, outputs and raw timings in DIR
#   MSSPICE=/path/to/msspice NGSPICE=/path/to/ngspice sh bench/step/run.sh
#
# Decks: vented-step.cir (msspice's Y devices), a copy of it with three .meas
# lines, and gen-spice.py's plain-SPICE version of the same circuit (its port
# resistance constant, at its 400 Hz value) for msspice (the same .step line)
# and for ngspice (a .control loop: alter, ac, wrdata; and the same loop
# without wrdata). Every CSV and the wrdata file carry 16 significant digits.
#
# Checks once (bench/step/check.py): the native and the SPICE deck in msspice
# agree to 1e-9 on a sweep at 400 Hz alone, where they are the same circuit,
# and their differences over the whole sweep are reported; msspice and
# ngspice agree to 1e-9 on |Z| and |p| of the SPICE deck at every point of
# every variant. Then RUNS rounds, each running every configuration once in
# an order that rotates from round to round; medians of wall time (ns clock),
# CPU time (user + system) and peak RSS (/usr/bin/time). Then one run of each
# msspice deck with --stats (1 thread) and its phase split per variant.
# Fails only if a program fails or the values disagree, never on speed.
set -u
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
MSSPICE=${MSSPICE:-$top/build/msspice}
NGSPICE=${NGSPICE:-ngspice}
RUNS=${RUNS:-5}
N=1000                                  # variants, as in vented-step.cir's .step line

. "$top/bench/lib.sh"
need "$NGSPICE" ngspice
need python3 python3
start
cd "$tmp" || exit 2

cp "$here/vented-step.cir" native.cir || exit 2
{ grep -v '^\.end$' native.cir
  echo '* measures: the upper impedance peak, the box tuning (the impedance minimum below it), SPL at 400 Hz'
  echo '.meas ac fhi MAXAT zm(v1)'
  echo '.meas ac fb MINAT zm(v1) FROM=200 TO=fhi'
  echo '.meas ac spl400 FIND spl(xorig.front, xorig.mouth, r=0.05) AT=400'
  echo '.end'; } > meas.cir
python3 "$here/gen-spice.py" -d . || die "gen-spice.py failed"
mv vented-spice-step.cir spice.cir && mv vented-spice-ngspice.cir ng.cir &&
    mv vented-spice-ngspice-nowrite.cir ng-nowrite.cir || exit 2

echo "msspice: $msspice_src ($(cd "$top" && git log -1 --format='%h %cd' --date=format:'%Y-%m-%d %H:%M' 2>/dev/null)$(cd "$top" && [ -n "$(git status --short -uno 2>/dev/null)" ] && echo ', tree has uncommitted changes'))"
echo "ngspice: $("$NGSPICE" -v 2>/dev/null | grep -m1 -o 'ngspice-[0-9][0-9.]*')"
echo "machine: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'), $(awk '/MemTotal/ {printf "%.1f GiB", $2 / 1048576}' /proc/meminfo)"
echo "load:    $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min) at the start"
echo "decks:   in $tmp: native.cir, meas.cir, spice.cir, ng.cir, ng-nowrite.cir; $N variants x 200 points; $RUNS rounds"
echo

# --- checks, once --------------------------------------------------------------
ms() { "$MSSPICE" run "$@" --digits 16 2> ms.err || { cat ms.err >&2; die "msspice failed: $*"; }; }
echo "check 1: native Y devices against SPICE elements, msspice, sweep at 400 Hz only (same circuit there):"
for d in native spice; do sed 's/^\.ac .*/.ac lin 1 400 400/' $d.cir > $d-400.cir; ms $d-400.cir -o $d-400.csv; done
python3 "$here/check.py" spice native-400.csv spice-400.csv --rtol 1e-9 || die "native and SPICE decks disagree at 400 Hz"
echo "check 1b: the same over the whole sweep (the SPICE port resistance is constant: report only):"
ms native.cir -o native.csv
ms spice.cir -o spice.csv
python3 "$here/check.py" spice native.csv spice.csv || die "check.py failed"
echo "check 2: msspice against ngspice on the SPICE deck, every variant and point:"
"$NGSPICE" -b ng.cir > ng.out 2> ng.err || { tail -5 ng.err >&2; die "ngspice failed"; }
grep -i 'error' ng.out ng.err && die "ngspice reported errors (ng.out, ng.err)"
python3 "$here/check.py" ngspice spice.csv vented-ngspice.txt --rtol 1e-9 || die "msspice and ngspice disagree"
ms meas.cir --meas meas.csv -o /dev/null
rows=$(wc -l < native.csv); mrows=$(wc -l < meas.csv)
empty=$(grep -c ',,\|,$' meas.csv)
[ "$rows" -eq $((N * 200 + 1)) ] && [ "$mrows" -eq $((N + 1)) ] && [ "$empty" -eq 0 ] ||
    die "native.csv has $rows lines, meas.csv $mrows ($empty with a measure not found)"
echo "check 3: native.csv has $rows lines (header + $N x 200), meas.csv $mrows (header + $N, every measure found)"
echo

# --- timing ----------------------------------------------------------------------
# NAME:THREADS; ngspice's thread count is "-"
configs="ms-native:2 ms-native:1 ms-meas:2 ms-meas:1 ms-spice:2 ms-spice:1 ngspice:- ngspice-nowrite:-"
raw=times.tsv
printf 'round\tconfig\tthreads\twall_s\tcpu_s\tpeak_rss_kib\n' > "$raw"
now() { date +%s.%N; }

run_one() {   # $1 round, $2 config, $3 threads
    t0=$(now)
    case $2 in
        ms-native) OMP_NUM_THREADS=$3 "$TIME" -f '%M %U %S' -o time.out "$MSSPICE" run native.cir -o timed.csv --digits 16 ;;
        ms-meas)   OMP_NUM_THREADS=$3 "$TIME" -f '%M %U %S' -o time.out "$MSSPICE" run meas.cir --meas timed-meas.csv -o /dev/null --digits 16 ;;
        ms-spice)  OMP_NUM_THREADS=$3 "$TIME" -f '%M %U %S' -o time.out "$MSSPICE" run spice.cir -o timed.csv --digits 16 ;;
        ngspice)   "$TIME" -f '%M %U %S' -o time.out "$NGSPICE" -b ng.cir ;;
        ngspice-nowrite) "$TIME" -f '%M %U %S' -o time.out "$NGSPICE" -b ng-nowrite.cir ;;
    esac > /dev/null 2>&1
    st=$?
    t1=$(now)
    [ $st -eq 0 ] || die "$2 (threads $3) failed in round $1"
    set -- "$1" "$2" "$3" "$(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.4f", b - a}')" \
        "$(tail -n 1 time.out | awk '{printf "%.2f", $2 + $3}')" "$(tail -n 1 time.out | awk '{print $1}')"
    printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$@" >> "$raw"
    printf '  round %s  %-15s threads %s  wall %7.3f s  cpu %6.2f s  %7s KiB\n' "$@"
}

echo "timed runs:"
r=1
while [ $r -le "$RUNS" ]; do
    for c in $(rotated "$r" $configs); do run_one "$r" "${c%%:*}" "${c##*:}"; done
    r=$((r + 1))
done
echo
echo "load:    $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min) at the end"
echo

python3 - "$raw" "$RUNS" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1]), delimiter="\t"))
med = {}
for key in dict.fromkeys((r["config"], r["threads"]) for r in rows):
    sel = [r for r in rows if (r["config"], r["threads"]) == key]
    w = [float(r["wall_s"]) for r in sel]
    med[key] = (statistics.median(w), min(w), max(w), statistics.median(float(r["cpu_s"]) for r in sel),
                statistics.median(int(r["peak_rss_kib"]) for r in sel) / 1024.0)
what = {"ms-native": "msspice, Y devices, full CSV", "ms-meas": "msspice, Y devices, --meas, -o /dev/null",
        "ms-spice": "msspice, SPICE elements, full CSV", "ngspice": "ngspice loop, wrdata",
        "ngspice-nowrite": "ngspice loop, no wrdata"}
ng, ngn = med[("ngspice", "-")], med[("ngspice-nowrite", "-")]
print(f"medians of {sys.argv[2]} rounds; ratios are ngspice / this row (above 1: this row is faster or smaller),")
print("against ngspice's loop with wrdata and without it; CPU = user + system")
print()
print("| configuration | threads | wall (s) | wall min-max (s) | CPU (s) | peak RSS (MiB) | wall ratio (wrdata) | wall ratio (no wrdata) | RSS ratio (wrdata) |")
print("|---|---|---:|---:|---:|---:|---:|---:|---:|")
for (c, t), m in med.items():
    print(f"| {what[c]} | {t} | {m[0]:.3f} | {m[1]:.3f}-{m[2]:.3f} | {m[3]:.2f} | {m[4]:.1f} | "
          f"{ng[0] / m[0]:.2f}x | {ngn[0] / m[0]:.2f}x | {ng[4] / m[4]:.2f}x |")
PY
[ -n "${KEEP:-}" ] && echo "raw timings: $tmp/$raw"
echo

# --- phase split, once per msspice deck, 1 thread ---------------------------------
echo "msspice --stats, OMP_NUM_THREADS=1, once (per variant = total / $N):"
for d in native spice; do
    t0=$(now)
    OMP_NUM_THREADS=1 "$MSSPICE" run $d.cir -o stats.csv --digits 16 --stats 2> stats.err > /dev/null ||
        { cat stats.err >&2; die "msspice --stats failed on $d.cir"; }
    t1=$(now)
    python3 - "$d.cir" stats.err "$(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}')" "$N" <<'PY'
import re, sys
deck, err, wall, n = sys.argv[1], open(sys.argv[2]).read(), float(sys.argv[3]), int(sys.argv[4])
counts = re.search(r"msspice: (\d+) variants.*", err)
secs = re.search(r"seconds: (.*?) \(", err)
print(f"  {deck}: {counts.group(0)[9:] if counts else '?'}")
phases = [(k.strip(), float(v)) for k, v in (p.rsplit(" ", 1) for p in secs.group(1).split(", "))]
for k, v in phases + [("in no phase (parse, setup, CSV formatting, exit)", wall - sum(v for _, v in phases)),
                      ("wall time", wall)]:
    print(f"    {k:50s} {v:8.4f} s  {v / n * 1e6:8.1f} us/variant")
PY
done
exit 0
