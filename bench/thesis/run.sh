#!/bin/sh
# The thesis's design studies with both couplings of the FEA diaphragm: the
# two-port YZFEA2 of the shipped decks and the thesis's one-port (the same
# decks with -D oneport=1, eq. 43's single velocity):
#   taguchi      netlists/microspeaker-taguchi.cir (Tables 4-6: the L9, its
#                analysis, and the reference design alone, .doe removed)
#   table8       netlists/vented-fea-opt.cir (Table 8's SQP search) and the
#                lumped netlists/microspeaker-vented-opt.cir beside it
#   eq71         netlists/microspeaker-eq71.cir (section 5's eq. 71 on the FEA
#                model: a CMA-ES global phase, 8 x 8 evaluations, then the
#                deck's SQP from its best point; and DIRECT, 150 evaluations)
#   fea-pareto   netlists/microspeaker-fea-pareto.cir (eq. 63's f0, SPL-bar
#                and STD as a front, NSGA-II 32 x 11, two-port only) and
#                Table 6's optima and the L9's placed against it
#                (bench/thesis/front63.py)
#   corrugation  netlists/microspeaker-corrugation.cir (Table 7; 20-30 min
#                and 5 GB the first time: five fine corrugated meshes)
# Each study's measures go to OUT (KEEP=DIR, or a scratch directory), its
# wall time and peak RSS to OUT/STUDY-P.time (P = 2 two-port, 1 one-port),
# and bench/thesis/tables.py prints the tables of docs/design-studies.md and
# docs/table7.md from them. Both couplings share one FEA cache (by default
# OUT/cache, or MSSPICE_CACHE): a model's cached 2x2 mobility does not
# depend on how the circuit couples it, so the one-port runs solve no FEA
# the two-port runs solved.
#
#   sh bench/thesis/run.sh                    every study (two hours or more)
#   KEEP=DIR sh bench/thesis/run.sh taguchi   one study, its files kept in DIR
# A benchmark, not a test: it fails only if a run fails.
set -u
top=$(cd "$(dirname "$0")/../.." && pwd)
MSSPICE=${MSSPICE:-$top/build/msspice}
. "$top/bench/lib.sh"
[ -x "$MSSPICE" ] || die "no msspice at $MSSPICE: run make first"
scratch
export MSSPICE_CACHE=${MSSPICE_CACHE:-$tmp/cache}
cd "$top"
studies=${*:-taguchi table8 eq71 fea-pareto corrugation}

timed() {   # $1 = the time file, then the command
    t=$1; shift
    /usr/bin/time -f '%e %M' -o "$t" "$@" || die "failed: $*"
}

for s in $studies; do
    for p in 2 1; do
        o=$((p == 1))
        case $s in
        taguchi)
            timed "$tmp/taguchi-$p.time" "$MSSPICE" run netlists/microspeaker-taguchi.cir -D oneport=$o \
                --meas "$tmp/taguchi-$p.csv" --doe "$tmp/taguchi-doe-$p.csv" -o /dev/null 2> "$tmp/taguchi-$p.err"
            sed '/^\.doe/d' netlists/microspeaker-taguchi.cir > "$tmp/reference.cir"
            "$MSSPICE" run "$tmp/reference.cir" -D oneport=$o --meas "$tmp/taguchi-ref-$p.csv" -o /dev/null \
                2> /dev/null || die "the reference design failed" ;;
        table8)
            timed "$tmp/table8-$p.time" "$MSSPICE" run netlists/vented-fea-opt.cir -D oneport=$o \
                --opt "$tmp/table8-hist-$p.csv" --meas "$tmp/table8-$p.csv" -o /dev/null 2> "$tmp/table8-$p.err"
            [ $p = 2 ] && { timed "$tmp/table8-lumped.time" "$MSSPICE" run netlists/microspeaker-vented-opt.cir \
                --opt "$tmp/table8-hist-lumped.csv" --meas "$tmp/table8-lumped.csv" -o /dev/null \
                2> "$tmp/table8-lumped.err"; } ;;
        eq71)
            # the global phase: the deck's search replaced by CMA-ES over the same bounds
            sed 's/^\.optimize sqp \(.*\) xtol=[^ ]*$/.optimize cmaes \1 pop=8 gen=7/' \
                netlists/microspeaker-eq71.cir > "$tmp/eq71-cmaes.cir"
            timed "$tmp/eq71-global-$p.time" "$MSSPICE" run "$tmp/eq71-cmaes.cir" -j 2 -D oneport=$o \
                --opt "$tmp/eq71-global-hist-$p.csv" --meas "$tmp/eq71-global-$p.csv" --digits 16 -o /dev/null \
                2> "$tmp/eq71-global-$p.err"
            # the local phase: the deck's SQP from the global phase's best point
            best=$(awk -F, 'NR == 3 {printf "-D hd=%s -D hr=%s -D dd=%s -D tt=%s", $2, $3, $4, $5}' \
                "$tmp/eq71-global-$p.csv")
            timed "$tmp/eq71-$p.time" "$MSSPICE" run netlists/microspeaker-eq71.cir -j 2 -D oneport=$o $best \
                --opt "$tmp/eq71-hist-$p.csv" --meas "$tmp/eq71-$p.csv" -o /dev/null 2> "$tmp/eq71-$p.err"
            sed 's/^\.optimize sqp \(.*\) xtol=[^ ]*$/.optimize direct \1 maxeval=150/' \
                netlists/microspeaker-eq71.cir > "$tmp/eq71-direct.cir"
            timed "$tmp/eq71-direct-$p.time" "$MSSPICE" run "$tmp/eq71-direct.cir" -D oneport=$o \
                --opt "$tmp/eq71-direct-hist-$p.csv" --meas "$tmp/eq71-direct-$p.csv" -o /dev/null \
                2> "$tmp/eq71-direct-$p.err" ;;
        fea-pareto)
            [ $p = 2 ] || continue
            timed "$tmp/fea-pareto.time" "$MSSPICE" run netlists/microspeaker-fea-pareto.cir -j 2 \
                --opt "$tmp/fea-pareto-all.csv" --meas "$tmp/fea-pareto-front.csv" -o /dev/null \
                2> "$tmp/fea-pareto.err"
            # the designs placed against the front: the deck without its search, one run each
            sed '/^\.optimize/d; /^\.constraint/d' netlists/microspeaker-fea-pareto.cir > "$tmp/fea-pareto-one.cir"
            : > "$tmp/fea-pareto-placed.csv"
            while IFS=: read -r label hd hr dd tt; do
                "$MSSPICE" run "$tmp/fea-pareto-one.cir" -D hd=$hd -D hr=$hr -D dd=$dd -D tt=$tt \
                    --meas "$tmp/one.csv" -o /dev/null 2> /dev/null || die "a placed design failed"
                [ -s "$tmp/fea-pareto-placed.csv" ] ||
                    sed -n '1s/^/label,hd,hr,dd,tt,/p' "$tmp/one.csv" > "$tmp/fea-pareto-placed.csv"
                sed -n "2s/^/$label,$hd,$hr,$dd,$tt,/p" "$tmp/one.csv" >> "$tmp/fea-pareto-placed.csv"
            done <<'EOD'
run 7 (Table 6's optimum):0.75e-3:0.2e-3:4e-3:29e-6
run 5 (the L9's optimum here):0.5e-3:0.4e-3:4e-3:28e-6
the L9's predicted optimum:0.75e-3:0.4e-3:4e-3:30e-6
EOD
            ;;
        corrugation)
            timed "$tmp/corrugation-$p.time" "$MSSPICE" run netlists/microspeaker-corrugation.cir -D oneport=$o \
                --meas "$tmp/corrugation-$p.csv" -o "$tmp/corrugation-sweep-$p.csv" 2> "$tmp/corrugation-$p.err" ;;
        *) die "unknown study '$s' (taguchi table8 eq71 fea-pareto corrugation)" ;;
        esac
    done
done
/usr/bin/python3 "$top/bench/thesis/tables.py" "$tmp" $studies
