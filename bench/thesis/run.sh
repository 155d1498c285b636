#!/bin/sh
# The thesis's design studies with both couplings of the FEA diaphragm: the
# two-port YZFEA2 of the shipped decks and the thesis's one-port (the same
# decks with -D oneport=1, eq. 43's single velocity):
#   taguchi      netlists/microspeaker-taguchi.cir (Tables 4-6: the L9, its
#                analysis, and the reference design alone, .doe removed)
#   table8       netlists/vented-fea-opt.cir (Table 8's SQP search) and the
#                lumped netlists/microspeaker-vented-opt.cir beside it
#   eq71         netlists/microspeaker-eq71.cir (section 5's eq. 71 by
#                DIRECT on the FEA model, 150 evaluations)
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
#   sh bench/thesis/run.sh                    every study (about an hour)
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
studies=${*:-taguchi table8 eq71 corrugation}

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
            timed "$tmp/eq71-$p.time" "$MSSPICE" run netlists/microspeaker-eq71.cir -D oneport=$o \
                --opt "$tmp/eq71-hist-$p.csv" --meas "$tmp/eq71-$p.csv" -o /dev/null 2> "$tmp/eq71-$p.err" ;;
        corrugation)
            timed "$tmp/corrugation-$p.time" "$MSSPICE" run netlists/microspeaker-corrugation.cir -D oneport=$o \
                --meas "$tmp/corrugation-$p.csv" -o "$tmp/corrugation-sweep-$p.csv" 2> "$tmp/corrugation-$p.err" ;;
        *) die "unknown study '$s' (taguchi table8 eq71 corrugation)" ;;
        esac
    done
done
/usr/bin/python3 "$top/bench/thesis/tables.py" "$tmp" $studies
