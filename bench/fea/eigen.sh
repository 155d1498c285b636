#!/bin/sh
# The modal basis's eigensolver, side by side: one variant of the shipped
# microspeaker deck (netlists/microspeaker-fea.cir, its .model dia shell63
# (ncorr=0): 104 modes below 40 kHz and two more), --no-cache, run
#   (l) with eigen=lanczos: ARPACK's single-vector Lanczos
#   (k) with the default, eigen=block: block Lanczos (fea/krylov.c)
#   (o) OLD=path/to/msspice, if given: another build on the default deck
# in interleaved rounds (l, k, o once per round), so that the machine's load
# falls on all alike. Prints the medians of wall time and of CPU time (user +
# system, children included: the mode count's solver process) and their
# ratios, the load average at the start and the end, and checks that the
# two solvers' outputs agree within RTOL (default 1e-7) with msspice diff.
#
#   sh bench/fea/eigen.sh                 RUNS=N rounds (default 7)
#   OLD=/tmp/base/build/msspice sh bench/fea/eigen.sh
#   DECK=other.cir MODEL=dia sh bench/fea/eigen.sh   another deck and model card
# A benchmark, not a test: it fails only if a run fails or the outputs
# disagree, never on speed.
set -u
top=$(cd "$(dirname "$0")/../.." && pwd)
MSSPICE=${MSSPICE:-$top/build/msspice}
RUNS=${RUNS:-7}
RTOL=${RTOL:-1e-7}
DECK=${DECK:-$top/netlists/microspeaker-fea.cir}
MODEL=${MODEL:-dia}
OLD=${OLD:-}

. "$top/bench/lib.sh"
[ -z "$OLD" ] || [ -x "$OLD" ] || die "no msspice at OLD=$OLD"
[ -f "$DECK" ] || die "no deck $DECK"
grep -q "^\.model  *$MODEL  *shell63 *(" "$DECK" || die "$DECK has no '.model $MODEL shell63 (...)' card"

start
[ -z "$OLD" ] || cp "$OLD" "$tmp/old" || exit 2
# the deck beside its own directory's files, the model card with eigen= added
dir=$(dirname "$DECK")
sed "s/^\(\.model  *$MODEL  *shell63 *(\)/\1eigen=lanczos /" "$DECK" > "$dir/.eigen-l.$$.cir"
sed "s/^\(\.model  *$MODEL  *shell63 *(\)/\1eigen=block /" "$DECK" > "$dir/.eigen-k.$$.cir"
trap 'rm -f "$dir/.eigen-l.$$.cir" "$dir/.eigen-k.$$.cir"; [ -n "${KEEP:-}" ] || rm -rf "$tmp"' EXIT
run() { # $1 = label, $2 = round, $3 = binary, $4 = deck
    "$TIME" -f '%e %U %S' -o "$tmp/t.$1.$2" "$3" run "$4" --no-cache -o "$tmp/z.$1.csv" 2> "$tmp/err.$1" ||
        { cat "$tmp/err.$1"; die "$1: msspice failed on $4"; }
}
echo "msspice: $msspice_src ($(cd "$top" && git rev-parse --short HEAD 2>/dev/null)$(cd "$top" && git diff --quiet HEAD -- 2>/dev/null || echo '+changes'))${OLD:+; old: $OLD}"
echo "deck:    ${DECK#"$top"/}, model $MODEL, --no-cache; OMP_NUM_THREADS=${OMP_NUM_THREADS:-unset}"
echo "load:    $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min) at the start"
i=1
while [ "$i" -le "$RUNS" ]; do
    run l "$i" "$tmp/msspice" "$dir/.eigen-l.$$.cir"
    run k "$i" "$tmp/msspice" "$dir/.eigen-k.$$.cir"
    [ -z "$OLD" ] || run o "$i" "$tmp/old" "$DECK"
    i=$((i + 1))
done
echo "load:    $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min) at the end"
"$tmp/msspice" diff "$tmp/z.l.csv" "$tmp/z.k.csv" --rtol "$RTOL" > "$tmp/diff" 2>&1 ||
    { cat "$tmp/diff"; die "eigen=block and eigen=lanczos differ beyond rtol $RTOL"; }
echo "agree:   $(tail -1 "$tmp/diff")"
if [ -n "$OLD" ]; then
    "$tmp/msspice" diff "$tmp/z.o.csv" "$tmp/z.k.csv" --rtol "$RTOL" > "$tmp/diff" 2>&1 ||
        { cat "$tmp/diff"; die "the old build and eigen=block differ beyond rtol $RTOL"; }
    cmp -s "$tmp/z.o.csv" "$tmp/z.l.csv" && echo "old:     the old build's output is eigen=lanczos's, byte for byte" ||
        echo "old:     the old build's output differs from eigen=lanczos's (within rtol: $(
            "$tmp/msspice" diff "$tmp/z.o.csv" "$tmp/z.l.csv" --rtol "$RTOL" 2>&1 | tail -1))"
fi
# CPU = user + system, per round
for l in l k o; do
    for f in "$tmp"/t."$l".*; do [ -f "$f" ] && awk '{print $1, $2 + $3}' "$f" > "$f.c"; done
done
cmed() { cat "$tmp"/t."$1".*.c | awk -v c="$2" '{print $c}' | sort -g |
         awk '{v[NR] = $1} END {print NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
all() { for f in "$tmp"/t."$1".*.c; do printf ' %s/%s' "$(cut -d' ' -f1 "$f")" "$(cut -d' ' -f2 "$f")"; done; }
echo
echo "| run | median wall, s | median CPU, s | wall/CPU per round, s |"
echo "|---|---:|---:|---|"
echo "| (l) eigen=lanczos | $(cmed l 1) | $(cmed l 2) |$(all l) |"
echo "| (k) eigen=block (default) | $(cmed k 1) | $(cmed k 2) |$(all k) |"
[ -z "$OLD" ] || echo "| (o) old build | $(cmed o 1) | $(cmed o 2) |$(all o) |"
echo
awk -v lw="$(cmed l 1)" -v lc="$(cmed l 2)" -v kw="$(cmed k 1)" -v kc="$(cmed k 2)" \
    'BEGIN {printf "ratios l/k: wall %.2fx, CPU %.2fx\n", lw / kw, lc / kc}'
[ -z "$OLD" ] || awk -v ow="$(cmed o 1)" -v oc="$(cmed o 2)" -v kw="$(cmed k 1)" -v kc="$(cmed k 2)" \
    'BEGIN {printf "ratios o/k: wall %.2fx, CPU %.2fx\n", ow / kw, oc / kc}'
