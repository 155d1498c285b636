# The sound-field library's studies (docs/radiation.md):
#   sh bench/field/run.sh [sphere|converge|box|speed|spin|cache|all] [RUNS]
# RUNS: timed runs of the speed and cache studies (default 3; the figures are medians).
# cache: the speed study's box through msspice run, cold (an empty cache
# directory) and cached (the entry the cold run wrote), side by side in each round,
# and the program's start alone (msspice --version); wall and processor (user +
# system) time, which the machine's load does not stretch.
# Builds the program against the library of the normal build (make first).
set -u
top=$(cd "$(dirname "$0")/../.." && pwd)
. "$top/bench/lib.sh"
[ -f "$top/build/libmsspice.a" ] || die "no build/libmsspice.a: run make first"
scratch
what=${1:-all} runs=${2:-3}
echo "machine: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'); load $(cut -d' ' -f1-3 /proc/loadavg)"
echo
if [ "$what" != cache ]; then
    cc=${CC:-cc}
    $cc -O2 -std=c11 -D_GNU_SOURCE -fopenmp -o "$tmp/fieldbench" "$top/bench/field/fieldbench.c" "$top/build/libmsspice.a" \
        $(make -s -C "$top" print-ldlibs) || die "fieldbench did not build"
    OMP_NUM_THREADS=2 "$tmp/fieldbench" "$what" "$runs" || die "fieldbench failed"
fi
[ "$what" = cache ] || [ "$what" = all ] || exit 0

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
