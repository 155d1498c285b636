#!/bin/sh
# FEA speed benchmark: the default microspeaker (.model dia shell63 (ncorr=0))
# timed three ways, side by side:
#   (a) msspice: modal analysis + a 400-point Z(f) sweep, 20 Hz - 20 kHz
#       (YZFEA driven by a 1 A current source, .ac dec 133 20 20k), --no-cache
#   (b) the same deck again with the Z(f) cache warm (MSSPICE_CACHE in the
#       scratch directory, no --no-cache)
#   (c) CalculiX (ccx) on the same mesh, exported by `msspice modes --inp`:
#       a *FREQUENCY step with the modes msspice keeps (all below
#       modesfactor x 20 kHz; the default modesfactor is read from
#       fea/config.c, MODESFACTOR= overrides it) and a *STEADY STATE DYNAMICS step
#       over 20 Hz - 20 kHz with the drive force on the coil's bottom ring
#       (*CLOAD, 0.13 N along z shared by its nodes), modal damping as in
#       msspice (0.16 below 4 kHz, 0.07 above), displacements to the .frd
#   (c0) for reference, the CalculiX *FREQUENCY step alone
#
#   sh bench/fea/run.sh           RUNS=N timed runs of each (default 5)
#   KEEP=DIR sh bench/fea/run.sh  keep decks, outputs and raw timings in DIR
#   CCX_THREADS=N                 OMP_NUM_THREADS for ccx (default 1, its own
#                                 default and its fastest here)
#
# CalculiX places its steady-state points per interval between distinct
# eigenfrequencies (bias 1: evenly within each); the points per interval are
# chosen so that the total is the smallest count >= 400, and the count is
# printed. Figures are medians over RUNS of wall time and peak RSS from
# /usr/bin/time -f '%e %M'; the rounds are interleaved (a, b, c, c0 once per
# round) so machine noise falls on all alike. A benchmark, not a test: it
# fails only if a program fails, never on speed.
set -u
top=$(cd "$(dirname "$0")/../.." && pwd)
MSSPICE=${MSSPICE:-$top/build/msspice}
CCX=${CCX:-ccx}
RUNS=${RUNS:-5}
CCX_THREADS=${CCX_THREADS:-1}

. "$top/bench/lib.sh"
need "$CCX" calculix-ccx
start
export MSSPICE_CACHE="$tmp/cache"
mkdir -p "$tmp/ccx"

# --- decks --------------------------------------------------------------------
cat > "$tmp/modes.cir" << 'EOF'
microspeaker
.model dia shell63 (ncorr=0)
.end
EOF
cat > "$tmp/sweep.cir" << 'EOF'
microspeaker: Z(f) = F/u_mean of the default shell63 model, 400 points
.model dia shell63 (ncorr=0)
I1 0 m1 AC 1
YZFEA z m1 0 model=dia
.ac dec 133 20 20k
.print ac vm(m1) vp(m1)
.end
EOF

# --- mesh, modal basis ----------------------------------------------------------
"$MSSPICE" modes "$tmp/modes.cir" -n 200 --inp "$tmp/base.inp" > "$tmp/modes.csv" 2> "$tmp/modes.err" ||
    { cat "$tmp/modes.err"; die "msspice modes failed"; }
nodes=$(awk '/^\*NODE/ {on = 1; next} /^\*/ {on = 0} on {n++} END {print n}' "$tmp/base.inp")
fixed=$(awk '/^\*BOUNDARY/ {on = 1; next} /^\*/ {on = 0} on {n++} END {print n}' "$tmp/base.inp")
free=$((6 * nodes - fixed))
note_dof=$(sed -n 's/.* \([0-9][0-9]*\) free DOF.*/\1/p' "$tmp/modes.err")
[ -z "$note_dof" ] || [ "$note_dof" = "$free" ] || die "free DOF: .inp gives $free, msspice says $note_dof"
mf=${MODESFACTOR:-$(sed -n 's/^ *fm->modes_factor = \([0-9.]*\);.*/\1/p' "$top/fea/config.c")}
[ -n "$mf" ] || die "cannot read the default modesfactor from fea/config.c: set MODESFACTOR="
ftop=$(awk -v m="$mf" 'BEGIN {print m * 20000}')
nmodes=$(awk -F, -v f="$ftop" 'NR > 1 && $2 < f {n++} END {print n + 0}' "$tmp/modes.csv")
[ "$nmodes" -lt 200 ] || die "200 modes all below $ftop Hz: raise -n"
# drive: the coil's free (bottom) edge, z = -hvc = -1 mm
awk -F, '/^\*NODE/ {on = 1; next} /^\*/ {on = 0} on && $4 + 0 < -0.999e-3 {print $1 + 0}' "$tmp/base.inp" > "$tmp/drive.nodes"
ndrive=$(wc -l < "$tmp/drive.nodes")
[ "$ndrive" -gt 0 ] || die "no coil bottom-ring nodes in the .inp"
mesh=$(awk '/^\*\*/ {print; exit}' "$tmp/base.inp" | sed 's/^\*\* msspice shell63 model dia: //')

# --- CalculiX decks ---------------------------------------------------------------
# $1 = output deck, $2 = 1 with the steady-state step, $3 = points per interval
ccx_deck() {
    {
        sed '/^\*STEP/,$d' "$tmp/base.inp"
        echo "*NSET, NSET=DRIVE"
        sed 's/$/,/' "$tmp/drive.nodes"
        # the load's nodes get a zero load in the *FREQUENCY step, as CalculiX
        # asks for shell nodes loaded in a later steady-state step
        printf '*STEP\n*FREQUENCY, STORAGE=YES\n%d\n*CLOAD\nDRIVE, 3, 0.\n*END STEP\n' "$nmodes"
        if [ "$2" = 1 ]; then
            printf '*STEP\n*STEADY STATE DYNAMICS\n20., 20000., %d, 1.\n*MODAL DAMPING\n' "$3"
            [ "$nlow" -gt 0 ] && printf '1, %d, 0.16\n' "$nlow"
            printf '%d, %d, 0.07\n' $((nlow + 1)) "$nmodes"
            printf '*CLOAD\nDRIVE, 3, %.10e\n*NODE FILE\nU\n*END STEP\n' "$(awk -v n="$ndrive" 'BEGIN {print 0.13 / n}')"
        fi
    } > "$1"
}
ccx_freqs() { # $1 = .dat: the eigenfrequencies, Hz, one a line
    awk '/E I G E N V A L U E   O U T P U T/ {on = 1; next} on && /P A R T I C I P A T I O N/ {exit}
         on && NF == 5 && $1 ~ /^[0-9]+$/ {print $4 + 0}' "$1"
}
nlow=0
ccx_deck "$tmp/ccx/freq.inp" 0 0
(cd "$tmp/ccx" && OMP_NUM_THREADS=$CCX_THREADS "$CCX" -i freq > freq.log 2>&1) || die "ccx -i freq failed (see $tmp/ccx/freq.log)"
ccx_freqs "$tmp/ccx/freq.dat" > "$tmp/ccx.freqs"
[ "$(wc -l < "$tmp/ccx.freqs")" -eq "$nmodes" ] || die "ccx returned $(wc -l < "$tmp/ccx.freqs") of $nmodes modes"
nlow=$(awk '$1 < 4000 {n++} END {print n + 0}' "$tmp/ccx.freqs")
# distinct eigenfrequencies inside the band split it into intervals
nint=$(sort -g "$tmp/ccx.freqs" | awk '$1 > 20 && $1 < 20000 { if (!n || $1 > last * (1 + 1e-6)) n++; last = $1 } END {print n + 1}')
ppi=$(( (399 + nint - 1) / nint + 1 ))
ccx_deck "$tmp/ccx/zf.inp" 1 "$ppi"

echo "msspice: $msspice_src ($("$MSSPICE" --version 2>&1 | head -1); $(cd "$top" && git rev-parse --short HEAD 2>/dev/null)$(cd "$top" && git diff --quiet HEAD -- 2>/dev/null || echo '+changes'))"
echo "ccx:     $("$CCX" -v 2>&1 | sed -n 's/^ *This is \(Version .*\)/CalculiX \1/p' | head -1), OMP_NUM_THREADS=$CCX_THREADS"
echo "machine: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'), $(awk '/MemTotal/ {printf "%.1f GiB", $2 / 1048576}' /proc/meminfo), $(uname -sr)"
echo "load:    $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min) at the start"
echo "mesh:    $mesh (S4); 6 x $nodes = $((6 * nodes)) DOF, $fixed constrained (rim 123456, coil 12) -> $free free"
echo "modes:   $nmodes below modesfactor $mf x 20 kHz = $ftop Hz (msspice's basis; CalculiX computes as many); drive: $ndrive nodes of the coil's bottom ring"
echo "runs:    $RUNS of each, interleaved; scratch $tmp"
echo

# --- timed rounds ---------------------------------------------------------------------
run_a() { "$TIME" -f '%e %M' -o "$tmp/t.$1.$2" "$MSSPICE" run "$tmp/sweep.cir" --no-cache -o "$tmp/z.a.csv" 2> "$tmp/err.a" ||
              { cat "$tmp/err.a"; die "msspice --no-cache failed"; }; }
run_b() { "$TIME" -f '%e %M' -o "$tmp/t.$1.$2" "$MSSPICE" run "$tmp/sweep.cir" -o "$tmp/z.b.csv" 2> "$tmp/err.b" ||
              { cat "$tmp/err.b"; die "msspice (cached) failed"; }; }
run_ccx() { # $1 = a|b|c|c0, $2 = round, $3 = job
    rm -f "$tmp/ccx/$3.frd" "$tmp/ccx/$3.dat" "$tmp/ccx/$3.eig" "$tmp/ccx/$3.sta" "$tmp/ccx/$3.cvg"
    (cd "$tmp/ccx" && OMP_NUM_THREADS=$CCX_THREADS "$TIME" -f '%e %M' -o "../t.$1.$2" "$CCX" -i "$3" > "$3.log" 2>&1) ||
        die "ccx -i $3 failed (see $tmp/ccx/$3.log)"
}
# fill the cache once, untimed
"$MSSPICE" run "$tmp/sweep.cir" -o "$tmp/z.fill.csv" 2> "$tmp/err.fill" || { cat "$tmp/err.fill"; die "msspice failed"; }
ls "$MSSPICE_CACHE"/*.zfea > /dev/null 2>&1 || die "no cache file in $MSSPICE_CACHE after a cached run"
i=1
while [ "$i" -le "$RUNS" ]; do
    run_a a "$i"; run_b b "$i"; run_ccx c "$i" zf; run_ccx c0 "$i" freq
    i=$((i + 1))
done
[ "$(awk -F, 'NR > 1' "$tmp/z.a.csv" | wc -l)" -eq 400 ] || die "the msspice sweep has $(awk 'NR > 1' "$tmp/z.a.csv" | wc -l) points, not 400"
cmp -s "$tmp/z.a.csv" "$tmp/z.b.csv" || die "cached and uncached Z(f) outputs differ"
ccx_points=$(grep '^ *100CL' "$tmp/ccx/zf.frd" | awk '{print $3}' | sort -gu | wc -l)
frd_mb=$(du -m "$tmp/ccx/zf.frd" | cut -f1)

all() { i=1; s=""; while [ "$i" -le "$RUNS" ]; do s="$s $(cut -d' ' -f1 "$tmp/t.$1.$i")"; i=$((i + 1)); done; echo "$s"; }
wa=$(med a 1); wb=$(med b 1); wc=$(med c 1); w0=$(med c0 1)
ra=$(med a 2); rb=$(med b 2); rc=$(med c 2); r0=$(med c0 2)
echo "frequencies: msspice 400 points (.ac dec 133 20 20k); CalculiX $ccx_points points, 20-20000 Hz,"
echo "             $ppi per interval between the $((nint - 1)) distinct eigenfrequencies in the band (.frd ${frd_mb} MB)"
echo
echo "| run | median wall, s | median peak RSS, MB | wall times, s |"
echo "|---|---:|---:|---|"
row() { printf '| %s | %.3f | %.1f |%s |\n' "$1" "$2" "$(awk -v k="$3" 'BEGIN {print k / 1024}')" "$4"; }
row "(a) msspice modes + 400-point Z(f), --no-cache" "$wa" "$ra" "$(all a)"
row "(b) msspice, cache warm" "$wb" "$rb" "$(all b)"
row "(c) CalculiX *FREQUENCY + *STEADY STATE DYNAMICS ($ccx_points pt)" "$wc" "$rc" "$(all c)"
row "(c0) CalculiX *FREQUENCY alone ($nmodes modes)" "$w0" "$r0" "$(all c0)"
echo
awk -v a="$wa" -v b="$wb" -v c="$wc" -v c0="$w0" 'BEGIN {
    printf "ratios: CalculiX / msspice (c/a) = %.1fx; CalculiX *FREQUENCY alone / msspice (c0/a) = %.1fx; cold / warm (a/b) = %.0fx\n", c / a, c0 / a, a / b
    printf "targets: (a) < 1 s: %s (%.3f s); c/a >= 10: %s (%.1fx); (b) < 0.1 s: %s (%.3f s)\n",
        (a < 1 ? "met" : "NOT met"), a, (c / a >= 10 ? "met" : "NOT met"), c / a, (b < 0.1 ? "met" : "NOT met"), b }'
echo "load:    $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min) at the end"
