# The sound-field library's studies (docs/radiation.md):
#   sh bench/field/run.sh [sphere|converge|box|speed|spin|cache|hit|all] [RUNS]
# RUNS (or the RUNS variable): timed runs of the speed, cache and hit studies (default 3; the figures are medians).
# cache: the speed study's box through msspice run, cold (an empty cache
# directory) and cached (the entry the cold run wrote), side by side in each round,
# and the program's start alone (msspice --version); wall and processor (user +
# system) time, which the machine's load does not stretch.
# hit: the same deck solved once (its entry written), then RUNS interleaved rounds
# of the cached run and of msspice --version, at -j 2 and -j 1, of this build and,
# with OLD=<another msspice>, of that one beside it (the same entry; the outputs
# must be the same bytes): medians of wall (ns clock) and processor time. MSSPICE_CACHE
# set: the entry is looked for there (the first run solves the box only if it is not).
# Builds the program against the library of the normal build (make first).
set -u
top=$(cd "$(dirname "$0")/../.." && pwd)
. "$top/bench/lib.sh"
[ -f "$top/build/libmsspice.a" ] || die "no build/libmsspice.a: run make first"
scratch
what=${1:-all} runs=${2:-${RUNS:-3}}
echo "machine: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'); load $(cut -d' ' -f1-3 /proc/loadavg)"
echo
if [ "$what" != cache ] && [ "$what" != hit ]; then
    cc=${CC:-cc}
    $cc -O2 -std=c11 -D_GNU_SOURCE -fopenmp -o "$tmp/fieldbench" "$top/bench/field/fieldbench.c" "$top/build/libmsspice.a" \
        $(make -s -C "$top" print-ldlibs) || die "fieldbench did not build"
    OMP_NUM_THREADS=2 "$tmp/fieldbench" "$what" "$runs" || die "fieldbench failed"
fi
[ "$what" = cache ] || [ "$what" = hit ] || [ "$what" = all ] || exit 0

# the speed study's box, radiators and frequencies (fieldbench.c: BOX_P, logspace(20, 5000, 200)),
# each mouth driven by 1 V through 10 ohm; the sum's SPL on the axis at 2 m, its power and DI
deck="$tmp/box20l.cir"
{
    echo "* the 20 l box of the speed study"
    echo ".model cab enclosure (shape=box w=0.2 h=0.35 d=0.29)"
    echo "V1 in 0 AC 1"
    echo "R1 in a 10"
    echo "YRADIATOR woofer a 0 a=80m enclosure=cab x=0 y=-0.06"
    echo "R2 in b 10"
    echo "YRADIATOR tweeter b 0 a=13m enclosure=cab x=0.03 y=0.09"
    echo "R3 in c 10"
    echo "YRADIATOR port c 0 a=25m enclosure=cab x=-0.06 y=0.12"
    awk 'BEGIN { printf ".ac list"; for (i = 0; i < 200; i++) printf " %.17g", 20 * (5000 / 20) ^ (i / 199); print "" }'
    echo ".print ac spl(woofer, tweeter, port, r=2) swl(woofer, tweeter, port) di(woofer, tweeter, port) i(R1)"
    echo ".end"
} > "$deck"
ms="$top/build/msspice"
if [ "$what" = hit ]; then
    ms_copy "$ms" "$tmp/new" || die "no $ms"
    builds=new
    if [ -n "${OLD:-}" ]; then ms_copy "$OLD" "$tmp/old" || die "no OLD at $OLD"; builds="old new"; fi
    export MSSPICE_CACHE="${MSSPICE_CACHE:-$tmp/cache.hit}"   # one set keeps its entry from an earlier round
    "$tmp/new/msspice" run "$deck" -j 2 -o "$tmp/cold.csv" --digits 17 || die "the first run failed"
    : > "$tmp/hit"
    # timed LABEL CMD...: a line "LABEL wall-us cpu-ms" into $tmp/hit; the processor time from perf
    # stat's task-clock where perf runs (to the microsecond), else /usr/bin/time's (to 10 ms)
    if perf stat -x, -e task-clock -o /dev/null true 2> /dev/null; then
        timed() { lab=$1; shift; t0=$(date +%s%N); perf stat -x, -e task-clock -o "$tmp/tm" "$@" || return 1; t1=$(date +%s%N)
                  echo "$lab $(( (t1 - t0) / 1000 )) $(awk -F, '/task-clock/ {print $1}' "$tmp/tm")" >> "$tmp/hit"; }
    else
        timed() { lab=$1; shift; t0=$(date +%s%N); /usr/bin/time -f '%U %S' -o "$tmp/tm" "$@" || return 1; t1=$(date +%s%N)
                  echo "$lab $(( (t1 - t0) / 1000 )) $(awk '{print ($1 + $2) * 1000}' "$tmp/tm")" >> "$tmp/hit"; }
    fi
    for r in $(seq "$runs"); do
        # the order turns from round to round
        if [ $((r % 2)) -eq 1 ]; then order=$builds; else order=$(echo "$builds" | awk '{for (i = NF; i; i--) printf "%s ", $i}'); fi
        for b in $order; do
            for j in 2 1; do
                timed "$b-j$j" "$tmp/$b/msspice" run "$deck" -j $j -o "$tmp/hit.$b.csv" --digits 17 --stats 2> "$tmp/stats" ||
                    die "$b's cached run failed"
                grep -q ' 0 enclosure solves;' "$tmp/stats" || die "$b's cached run solved the box again"
                cmp -s "$tmp/cold.csv" "$tmp/hit.$b.csv" || die "$b's cached output differs from the cold run's"
            done
            timed "$b-version" "$tmp/$b/msspice" --version > /dev/null || die "$b --version failed"
        done
    done
    echo "msspice run, the 20 l box's cache hit (200 frequencies, the outputs identical byte for byte),"
    echo "and msspice --version; medians of $runs interleaved rounds (ms):"
    for b in $builds; do
        for w in j2 j1 version; do
            awk -v c="$b-$w" '$1 == c { n++; wall[n] = $2 / 1000; cpu[n] = $3 }
                function med(v, n,   i, j, t) { for (i = 2; i <= n; i++) for (j = i; j > 1 && v[j - 1] > v[j]; j--) { t = v[j]; v[j] = v[j - 1]; v[j - 1] = t }
                                                return n % 2 ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2 }
                END { lo = wall[1]; hi = wall[1]; for (i = 2; i <= n; i++) { if (wall[i] < lo) lo = wall[i]; if (wall[i] > hi) hi = wall[i] }
                      printf "  %-12s wall %7.1f (%.1f .. %.1f)  processor %6.1f\n", c, med(wall, n), lo, hi, med(cpu, n) }' "$tmp/hit"
        done
    done
    echo "load at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
    exit 0
fi
for r in $(seq "$runs"); do
    export MSSPICE_CACHE="$tmp/cache.$r"
    rm -rf "$MSSPICE_CACHE"
    /usr/bin/time -f '%e %M %U %S' -o "$tmp/t.cold.$r" "$ms" run "$deck" -j 2 -o "$tmp/cold.$r.csv" 2> /dev/null ||
        die "the cold run failed"
    /usr/bin/time -f '%e %M %U %S' -o "$tmp/t.cached.$r" "$ms" run "$deck" -j 2 -o "$tmp/cached.$r.csv" --stats \
        2> "$tmp/stats.$r" || die "the cached run failed"
    # the floor of any run: the program's start alone (its libraries loaded and initialised)
    /usr/bin/time -f '%e %M %U %S' -o "$tmp/t.start.$r" "$ms" --version > /dev/null || die "msspice --version failed"
    grep -q ' 0 enclosure solves;' "$tmp/stats.$r" || die "the cached run solved the box again"
    cmp -s "$tmp/cold.$r.csv" "$tmp/cached.$r.csv" || die "the cached run's output differs from the cold run's"
    for w in cold cached start; do   # the processor time, user + system: what the load does not stretch
        awk '{ printf "%s %s %.2f\n", $1, $2, $3 + $4 }' "$tmp/t.$w.$r" > "$tmp/t.$w.$r.x" && mv "$tmp/t.$w.$r.x" "$tmp/t.$w.$r"
    done
    echo "round $r: cold $(cut -d' ' -f1 "$tmp/t.cold.$r") s (processor $(cut -d' ' -f3 "$tmp/t.cold.$r") s)," \
         "cached $(cut -d' ' -f1 "$tmp/t.cached.$r") s (processor $(cut -d' ' -f3 "$tmp/t.cached.$r") s)," \
         "entry $(du -k "$MSSPICE_CACHE"/*.field | cut -f1) kB; $(grep 'seconds:' "$tmp/stats.$r" | sed 's/ (load.*//;s/msspice: //')"
done
echo
echo "msspice run, the 20 l box (woofer 80 mm, tweeter 13 mm, port 25 mm), 200 frequencies 20 Hz .. 5 kHz, -j 2;"
echo "medians of $runs rounds, wall time of the whole run (outputs identical byte for byte):"
echo "  cold (empty cache): $(med cold 1) s, processor time $(med cold 3) s, peak RSS $(med cold 2) kB"
echo "  cached:             $(med cached 1) s, processor time $(med cached 3) s, peak RSS $(med cached 2) kB"
echo "  msspice --version:  $(med start 1) s, processor time $(med start 3) s (the start of any run)"
echo "load at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
