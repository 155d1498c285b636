#!/bin/sh
# FEA benchmark on two Gmsh meshes (bench/fea/cap.msh, a shallow spherical
# cap of 10 mm radius and 1 mm sag, and bench/fea/disc.msh, a flat disc of the
# same radius; see cap.geo and disc.geo), a 0.1 mm PEI-like film
# (e=3.35g nu=0.36 rho=1270 t=0.1m), clamped rim, 0.13 N spread by area over
# the surface, modal damping ratio 0.05 on every mode. For each mesh:
#   count  msspice's count of the modes below modesfactor x ftop (its note,
#          the inertia of K - w^2 M) against the modes its own ARPACK run
#          lists below the cut and against CalculiX: a *FREQUENCY step of
#          N + 20 modes on the mesh exported by `msspice modes --inp`; and
#          the first 10 eigenfrequencies of both
#   (a1)   msspice: modal analysis + 400-point Z(f), 20 Hz - 20 kHz
#          (.ac dec 133 20 20k), --no-cache, OMP_NUM_THREADS=1
#   (a2)   the same with the default thread count (OMP_NUM_THREADS unset)
#   (s1)   msspice modes -n 1: reading, assembly, the mode count and the
#          factorization, with almost no eigen work (one thread)
#   (s2)   msspice modes -n K: the same plus the K modes a sweep keeps
#   (c)    CalculiX (ccx, OMP_NUM_THREADS=1): *FREQUENCY with the K modes
#          msspice keeps + *STEADY STATE DYNAMICS over 20 Hz - 20 kHz, the
#          same nodal forces along z (*CLOAD), *MODAL DAMPING 0.05 on all
#          K modes, displacements to the .frd
#   (c0)   the CalculiX *FREQUENCY step alone
#   Z(f)   untimed: msspice's |Z| at CalculiX's frequencies (.ac list) against
#          CalculiX's, from the .frd of the last (c) run
# msspice keeps K = N + 2 modes: every mode below the cut and two past it
# (fea_model_modes in fea/model.c); CalculiX computes as many.
#
#   sh bench/fea/gmsh.sh           RUNS=N timed rounds (default 5)
#   KEEP=DIR sh bench/fea/gmsh.sh  keep decks, outputs and raw timings in DIR
#
# The meshes are committed, so gmsh is not needed; cap.geo and disc.geo say
# how to regenerate them. CalculiX places its steady-state points per
# interval between distinct eigenfrequencies (bias 1): the points per
# interval are the fewest that give at least 400 points, and the count is
# printed. Figures are medians over RUNS of wall time and peak RSS from
# /usr/bin/time -f '%e %M'; the rounds are interleaved (every run of both
# meshes once per round) so machine noise falls on all alike. A benchmark,
# not a test: it fails only if a program fails, never on speed or on a count
# (tests/cli/gmsh-count.sh gates the count).
set -u
top=$(cd "$(dirname "$0")/../.." && pwd)
MSSPICE=${MSSPICE:-$top/build/msspice}
CCX=${CCX:-ccx}
RUNS=${RUNS:-5}
meshes="cap disc"

. "$top/bench/lib.sh"
need "$CCX" calculix-ccx
start
export MSSPICE_CACHE="$tmp/cache"
mkdir -p "$tmp/ccx"

ccx_freqs() { # $1 = .dat: the eigenfrequencies, Hz, one a line
    awk '/E I G E N V A L U E   O U T P U T/ {on = 1; next} on && /P A R T I C I P A T I O N/ {exit}
         on && NF == 5 && $1 ~ /^[0-9]+$/ {print $4 + 0}' "$1"
}
ccx_run() { # $1 = job in $tmp/ccx, $2 = timing file or "": ccx, one thread
    rm -f "$tmp/ccx/$1.frd" "$tmp/ccx/$1.dat" "$tmp/ccx/$1.eig" "$tmp/ccx/$1.sta" "$tmp/ccx/$1.cvg"
    if [ -n "$2" ]; then
        (cd "$tmp/ccx" && OMP_NUM_THREADS=1 "$TIME" -f '%e %M' -o "$2" "$CCX" -i "$1" > "$1.log" 2>&1)
    else
        (cd "$tmp/ccx" && OMP_NUM_THREADS=1 "$CCX" -i "$1" > "$1.log" 2>&1)
    fi || die "ccx -i $1 failed (see $tmp/ccx/$1.log)"
}

# the tree's commit may be newer than the binary: its build time too
echo "msspice: $msspice_src ($("$MSSPICE" --version 2>&1 | head -1), built $(date -r "$msspice_src" '+%F %T'); tree at $(cd "$top" && git rev-parse --short HEAD 2>/dev/null)$(cd "$top" && git diff --quiet HEAD -- 2>/dev/null || echo '+changes'))"
echo "ccx:     $("$CCX" -v 2>&1 | sed -n 's/^ *This is \(Version .*\)/CalculiX \1/p' | head -1), OMP_NUM_THREADS=1"
echo "machine: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'), $(awk '/MemTotal/ {printf "%.1f GiB", $2 / 1048576}' /proc/meminfo), $(uname -sr)"
echo "blas:    $(readlink -f /usr/lib/x86_64-linux-gnu/libblas.so.3 2>/dev/null) (msspice and ccx both)"
echo "load:    $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min) at the start"
echo "runs:    $RUNS of each, interleaved; scratch $tmp"

# $1 = mesh, $2 = deck, $3 = modes, $4 = points per interval (0: no steady-state step)
deck() {
    M=$3 P=$4
    {
        sed '/^\*STEP/,$d' "$tmp/$1.inp"
        echo "*NSET, NSET=DRIVE"
        cut -d, -f1 "$tmp/$1.drive" | sed 's/$/,/'
        # the loaded nodes get a zero load in the *FREQUENCY step, as
        # CalculiX asks for shell nodes loaded in a later steady-state step
        printf '*STEP\n*FREQUENCY, STORAGE=YES\n%d\n*CLOAD\nDRIVE, 3, 0.\n*END STEP\n' "$M"
        if [ "$P" -gt 0 ]; then
            printf '*STEP\n*STEADY STATE DYNAMICS\n20., 20000., %d, 1.\n*MODAL DAMPING\n1, %d, 0.05\n*CLOAD\n' "$P" "$M"
            cat "$tmp/$1.drive"
            printf '*NODE FILE\nU\n*END STEP\n'
        fi
    } > "$2"
}

# --- per mesh: decks, the count check, the CalculiX decks ---------------------------
for g in $meshes; do
    cp "$top/bench/fea/$g.msh" "$tmp/$g.msh" || die "no bench/fea/$g.msh"
    card=".model $g shell63 (mesh=$g.msh e=3.35g nu=0.36 rho=1270 t=0.1m fix=rim:123456 drive=film radiate=film zeta=0.05)"
    printf '%s: modes\n%s\n.end\n' "$g" "$card" > "$tmp/$g.cir"
    printf '%s: Z(f) = F/u_mean, 400 points\n%s\nI1 0 m1 AC 1\nYZFEA z m1 0 model=%s\n.ac dec 133 20 20k\n.print ac vm(m1) vp(m1)\n.end\n' \
        "$g" "$card" "$g" > "$tmp/$g-sweep.cir"
    "$MSSPICE" modes "$tmp/$g.cir" -n 1 -o /dev/null 2> "$tmp/$g.note" || { cat "$tmp/$g.note"; die "msspice modes $g failed"; }
    # "... N nodes, E elements, D free DOF, ...; N modes below F Hz (modesfactor x ftop: ...)"
    nn=$(sed -n 's/.*: \([0-9]*\) nodes, .*/\1/p' "$tmp/$g.note")
    ne=$(sed -n 's/.* \([0-9]*\) elements, .*/\1/p' "$tmp/$g.note")
    dof=$(sed -n 's/.* \([0-9]*\) free DOF.*/\1/p' "$tmp/$g.note")
    nb=$(sed -n 's/.*; \([0-9]*\) modes below \([0-9.e+]*\) Hz .*/\1/p' "$tmp/$g.note")
    cut=$(sed -n 's/.*; \([0-9]*\) modes below \([0-9.e+]*\) Hz .*/\2/p' "$tmp/$g.note")
    [ -n "$nb" ] && [ -n "$cut" ] && [ -n "$dof" ] || { cat "$tmp/$g.note"; die "$g: no mode count in msspice's note"; }
    kept=$((nb + 2))
    # msspice's own list of N + 20 modes, and the mesh for CalculiX
    "$MSSPICE" modes "$tmp/$g.cir" -n $((nb + 20)) --inp "$tmp/$g.inp" -o "$tmp/$g.modes.csv" 2> /dev/null || die "msspice modes -n $((nb + 20)) $g failed"
    tail -n +2 "$tmp/$g.modes.csv" | cut -d, -f2 | sort -g > "$tmp/$g.ms"
    # nodal forces as msspice spreads drive= over a surface group: each
    # element's area / its node count to each node, 0.13 N in all; nodes with
    # Uz fixed (the rim) carry none, in msspice too
    awk -v F=0.13 'BEGIN { FS = "," }
        /^\*/ { sec = toupper($0); next }
        sec ~ /^\*NODE/ { x[$1 + 0] = $2; y[$1 + 0] = $3; z[$1 + 0] = $4 }
        sec ~ /^\*ELEMENT/ {
            nv = NF - 1; for (k = 1; k <= nv; k++) v[k] = $(k + 1) + 0
            # |d1 x d2| / 2: the diagonals of a quad, two sides of a triangle (msspice: fea_shell_frame)
            if (nv == 4) { a = v[1]; b = v[3]; c = v[2]; d = v[4] } else { a = v[1]; b = v[2]; c = v[1]; d = v[3] }
            p1 = x[b] - x[a]; p2 = y[b] - y[a]; p3 = z[b] - z[a]; q1 = x[d] - x[c]; q2 = y[d] - y[c]; q3 = z[d] - z[c]
            A = sqrt((p2 * q3 - p3 * q2) ^ 2 + (p3 * q1 - p1 * q3) ^ 2 + (p1 * q2 - p2 * q1) ^ 2) / 2
            for (k = 1; k <= nv; k++) w[v[k]] += A / nv
            tot += A }
        sec ~ /^\*BOUNDARY/ && $2 + 0 == 3 { fixed[$1 + 0] = 1 }
        END { for (i in w) if (!fixed[i]) printf "%d, 3, %.10e\n", i, F * w[i] / tot }' "$tmp/$g.inp" | sort -n > "$tmp/$g.drive"
    ndrive=$(wc -l < "$tmp/$g.drive")
    [ "$ndrive" -gt 0 ] || die "$g: no driven nodes"
    deck "$g" "$tmp/ccx/$g-count.inp" $((nb + 20)) 0
    ccx_run "$g-count" ""
    ccx_freqs "$tmp/ccx/$g-count.dat" | sort -g > "$tmp/$g.ccx"
    [ "$(wc -l < "$tmp/$g.ccx")" -eq $((nb + 20)) ] || die "$g: ccx returned $(wc -l < "$tmp/$g.ccx") of $((nb + 20)) modes"
    ms_below=$(awk -v f="$cut" '$1 < f' "$tmp/$g.ms" | wc -l)
    ccx_below=$(awk -v f="$cut" '$1 < f' "$tmp/$g.ccx" | wc -l)
    # distinct eigenfrequencies inside the band split it into intervals
    nint=$(awk '$1 > 20 && $1 < 20000 { if (!n || $1 > last * (1 + 1e-6)) n++; last = $1 } END {print n + 1}' "$tmp/$g.ccx")
    ppi=$(( (399 + nint - 1) / nint + 1 ))
    deck "$g" "$tmp/ccx/$g-zf.inp" "$kept" "$ppi"
    deck "$g" "$tmp/ccx/$g-freq.inp" "$kept" 0
    fixed=$(awk '/^\*BOUNDARY/ {on = 1; next} /^\*/ {on = 0} on {n++} END {print n + 0}' "$tmp/$g.inp")
    echo
    echo "$g: $nn nodes, $ne S4 elements (bench/fea/$g.msh); 6 x $nn - $fixed constrained = $dof free DOF; drive: $ndrive nodes"
    echo "$g: modes below $cut Hz: msspice $nb (its note, the inertia count), msspice's ARPACK list $ms_below," \
        "CalculiX $ccx_below (of $((nb + 20)) computed): $( [ "$nb" -eq "$ms_below" ] && [ "$nb" -eq "$ccx_below" ] && echo agree || echo DIFFER)"
    echo "$g: nearest the cut: msspice $(awk -v f="$cut" '$1 < f {b = $1} $1 >= f && !a {a = $1} END {printf "%.1f / %.1f Hz", b, a}' "$tmp/$g.ms")," \
        "CalculiX $(awk -v f="$cut" '$1 < f {b = $1} $1 >= f && !a {a = $1} END {printf "%.1f / %.1f Hz", b, a}' "$tmp/$g.ccx")"
    echo "$g: first 10 eigenfrequencies, Hz (sorted lists; d = (msspice - ccx) / ccx):"
    paste -d' ' "$tmp/$g.ms" "$tmp/$g.ccx" | head -10 |
        awk '{ printf "    %2d  msspice %9.2f  ccx %9.2f  %+7.3f %%\n", NR, $1, $2, 100 * ($1 - $2) / $2 }'
    echo "$g: kept modes K = $kept; CalculiX steady state: $ppi points per interval, $nint intervals"
    echo "$kept" > "$tmp/$g.kept"
done
echo

# --- timed rounds ---------------------------------------------------------------------
ms_run() { # $1 = label, $2 = round, $3 = mesh, then the command's arguments
    l=$1 r=$2 m=$3; shift 3
    "$TIME" -f '%e %M' -o "$tmp/t.$m.$l.$r" "$@" 2> "$tmp/err.$m.$l" ||
        { cat "$tmp/err.$m.$l"; die "$m ($l): msspice failed"; }
}
i=1
while [ "$i" -le "$RUNS" ]; do
    for g in $meshes; do
        ms_run a1 "$i" "$g" env OMP_NUM_THREADS=1 "$MSSPICE" run "$tmp/$g-sweep.cir" --no-cache -o "$tmp/$g.z1.csv"
        ms_run a2 "$i" "$g" env -u OMP_NUM_THREADS "$MSSPICE" run "$tmp/$g-sweep.cir" --no-cache -o "$tmp/$g.z2.csv"
        ms_run s1 "$i" "$g" env OMP_NUM_THREADS=1 "$MSSPICE" modes "$tmp/$g.cir" -n 1 -o /dev/null
        ms_run s2 "$i" "$g" env OMP_NUM_THREADS=1 "$MSSPICE" modes "$tmp/$g.cir" -n "$(cat "$tmp/$g.kept")" -o /dev/null
        ccx_run "$g-zf" "$tmp/t.$g.c.$i"
        ccx_run "$g-freq" "$tmp/t.$g.c0.$i"
    done
    i=$((i + 1))
done

# --- Z(f) of both at CalculiX's frequencies (untimed) ----------------------------------
# CalculiX's u_mean as msspice's radiate= defines it, sum_e A_e (n_e . u_e) /
# sum_e A_e, here with lumped weights A_e / nv (msspice: consistent ones); a
# shell node's displacement is the mean of the two faces CalculiX expands it
# into (nodes nn + 3 (i - 1) + 1 and + 3 in the .frd). Prints f |Z| (Z = F / (j w u_mean)).
ccx_z() { # $1 = .inp, $2 = .frd
    awk -v F=0.13 'BEGIN { FS = ","; pi = atan2(0, -1) }
        FNR == NR && /^\*/ { sec = toupper($0); next }
        FNR == NR && sec ~ /^\*NODE/ { x[$1 + 0] = $2; y[$1 + 0] = $3; z[$1 + 0] = $4; if ($1 + 0 > nn) nn = $1 + 0; next }
        FNR == NR && sec ~ /^\*ELEMENT/ {
            nv = NF - 1; for (k = 1; k <= nv; k++) v[k] = $(k + 1) + 0
            if (nv == 4) { a = v[1]; b = v[3]; c = v[2]; d = v[4] } else { a = v[1]; b = v[2]; c = v[1]; d = v[3] }
            p1 = x[b] - x[a]; p2 = y[b] - y[a]; p3 = z[b] - z[a]; q1 = x[d] - x[c]; q2 = y[d] - y[c]; q3 = z[d] - z[c]
            n1 = p2 * q3 - p3 * q2; n2 = p3 * q1 - p1 * q3; n3 = p1 * q2 - p2 * q1; l = sqrt(n1 * n1 + n2 * n2 + n3 * n3)
            for (k = 1; k <= nv; k++) { W1[v[k]] += n1 / 2 / nv; W2[v[k]] += n2 / 2 / nv; W3[v[k]] += n3 / 2 / nv }
            tot += l / 2; next }
        FNR == NR { next }
        /^ *100CL/ { split($0, h, " "); f = h[3] + 0; next }
        /^ -4  DISPI/ { blk = 2; next }
        /^ -4  DISP / { blk = 1; next }
        /^ -4/ { blk = 0; next }
        blk && /^ -1/ {
            k = substr($0, 4, 10) + 0; if (k <= nn) next
            i = int((k - nn - 1) / 3) + 1
            s = (W1[i] * substr($0, 14, 12) + W2[i] * substr($0, 26, 12) + W3[i] * substr($0, 38, 12)) / 2 / tot
            if (blk == 1) ur[f] += s; else ui[f] += s }
        END { for (f in ur) { w = 2 * pi * f; printf "%.10g %.6e\n", f, F / (w * sqrt(ur[f] ^ 2 + ui[f] ^ 2)) } }' "$1" "$2" | sort -g
}
for g in $meshes; do
    ccx_z "$tmp/$g.inp" "$tmp/ccx/$g-zf.frd" > "$tmp/$g.zccx"
    { sed -n '1,2p' "$tmp/$g-sweep.cir"; printf 'I1 0 m1 AC 1\nYZFEA z m1 0 model=%s\n.ac list' "$g"
      awk '{printf " %s", $1}' "$tmp/$g.zccx"; printf '\n.print ac vm(m1)\n.end\n'; } > "$tmp/$g-list.cir"
    OMP_NUM_THREADS=1 "$MSSPICE" run "$tmp/$g-list.cir" --no-cache -o "$tmp/$g.zlist.csv" 2> "$tmp/err.$g.list" ||
        { cat "$tmp/err.$g.list"; die "$g: msspice at CalculiX's frequencies failed"; }
    # d = |Z| msspice / |Z| CalculiX - 1: median and 90th percentile of |d|, the largest, and d at 20 Hz (the stiffness)
    tail -n +2 "$tmp/$g.zlist.csv" | tr ',' ' ' | paste -d' ' - "$tmp/$g.zccx" |
        awk '{ d = 100 * ($2 / $4 - 1); print (d < 0 ? -d : d), $1, d }' | sort -g |
        awk -v g="$g" '{ a[NR] = $1; f[NR] = $2; d[NR] = $3; if ($2 == 20) d20 = $3 }
            END { printf "%s: |Z| at CalculiX'"'"'s %d frequencies, msspice against CalculiX: median |d| %.2f %%, 90th percentile %.2f %%, largest %+.1f %% at %.0f Hz; %+.2f %% at 20 Hz\n",
                  g, NR, a[int((NR + 1) / 2)], a[int(0.9 * NR)], d[NR], f[NR], d20 }'
done
echo

all() { i=1; s=""; while [ "$i" -le "$RUNS" ]; do s="$s $(cut -d' ' -f1 "$tmp/t.$1.$i")"; i=$((i + 1)); done; echo "$s"; }
row() { printf '| %s | %.2f | %.0f |%s |\n' "$1" "$(med "$2" 1)" "$(awk -v k="$(med "$2" 2)" 'BEGIN {print k / 1024}')" "$(all "$2")"; }
for g in $meshes; do
    [ "$(awk 'NR > 1' "$tmp/$g.z1.csv" | wc -l)" -eq 400 ] || die "$g: the msspice sweep has $(awk 'NR > 1' "$tmp/$g.z1.csv" | wc -l) points, not 400"
    cmp -s "$tmp/$g.z1.csv" "$tmp/$g.z2.csv" || echo "$g: note: Z(f) with 1 and with default threads differ"
    pts=$(grep '^ *100CL' "$tmp/ccx/$g-zf.frd" | awk '{print $3}' | sort -gu | wc -l)
    kept=$(cat "$tmp/$g.kept")
    echo "$g: msspice 400 points; CalculiX $pts points (.frd $(du -m "$tmp/ccx/$g-zf.frd" | cut -f1) MB)"
    echo
    echo "| $g | median wall, s | median peak RSS, MB | wall times, s |"
    echo "|---|---:|---:|---|"
    row "(a1) msspice modal + 400-point Z(f), --no-cache, 1 thread" "$g.a1"
    row "(a2) msspice, the same, default threads ($(nproc))" "$g.a2"
    row "(s1) msspice modes -n 1, 1 thread" "$g.s1"
    row "(s2) msspice modes -n $kept, 1 thread" "$g.s2"
    row "(c) CalculiX *FREQUENCY ($kept modes) + *STEADY STATE DYNAMICS ($pts points), 1 thread" "$g.c"
    row "(c0) CalculiX *FREQUENCY alone ($kept modes), 1 thread" "$g.c0"
    awk -v a1="$(med "$g.a1" 1)" -v a2="$(med "$g.a2" 1)" -v c="$(med "$g.c" 1)" -v c0="$(med "$g.c0" 1)" -v g="$g" 'BEGIN {
        printf "\n%s: CalculiX / msspice: c/a1 = %.1fx, c/a2 = %.1fx; c0/a1 = %.1fx; target c/a1 >= 10: %s\n\n",
            g, c / a1, c / a2, c0 / a1, (c / a1 >= 10 ? "met" : "NOT met") }'
done
echo "load:    $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min) at the end"
