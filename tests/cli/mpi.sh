#!/bin/sh
# mpirun -n 1, 2 and 3 of the MPI build (make MPI=1, which make check
# makes) gives exactly the serial run's bytes, sweep and measures, for a
# lumped .step deck (60 variants over the ranks, handed out in chunks as
# ranks finish), a .doe L9 with a coarse FEA model (9 FEA solves spread,
# one cache shared) and an .optimize deck (rank 0's search, each batch of
# evaluations shared: the --opt history too is the serial one, and rank 0
# solves fewer variants than the serial run), and a pareto search likewise
# (each generation's population shared).
set -eu
MSSPICE=${MSSPICE:-build/msspice}
MPI_BIN=${MSSPICE_MPI:-build-mpi/msspice}
[ -x "$MPI_BIN" ] || { echo "FAIL: no $MPI_BIN: build it with make MPI=1 (make check does)"; exit 1; }
command -v mpirun > /dev/null || { echo "FAIL: no mpirun (Debian: openmpi-bin)"; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
export MSSPICE_CACHE="$t/cache"
sed -n '/^cat > "$t\/rc.cir"/,/^EOD/p' tests/cli/shard.sh | sed '1d;$d' > "$t/rc.cir"
sed -n '/^cat > "$t\/doe.cir"/,/^EOD/p' tests/cli/shard.sh | sed '1d;$d' > "$t/doe.cir"
cat > "$t/opt.cir" <<'EOD'
least squares in two variables
.param a=0.5 b=0.5
V1 1 0 AC 1
R1 1 2 1
R2 2 0 {1 + (a - 1.5)^2 + (b - 2.5)^2}
.ac list 100
.print ac vm(2)
.meas ac q FIND vm(2) AT=100
.optimize sqp min q a=0.5,0,5 b=0.5,0,5
.end
EOD
sed 's/^\.optimize .*/.meas ac r PARAM={(a-1)^2 + b}\n.optimize pareto min q r a=0.5,0,5 b=0.5,0,5 pop=12 gen=4/' "$t/opt.cir" > "$t/par.cir"
for deck in rc doe opt par; do
    $MSSPICE run "$t/$deck.cir" -o "$t/$deck.csv" --meas "$t/$deck.meas" --opt "$t/$deck.hist" --stats 2> "$t/serr"
    serial=$(sed -n 's/^msspice: \([0-9]*\) variants.*/\1/p' "$t/serr")
    for n in 1 2 3; do
        rm -rf "$t/cache"
        mpirun --oversubscribe -n $n "$MPI_BIN" run "$t/$deck.cir" -o "$t/m.csv" --meas "$t/m.meas" --opt "$t/m.hist" \
            --stats 2> "$t/err" > /dev/null || { echo "FAIL: mpirun -n $n $deck"; tail -5 "$t/err"; exit 1; }
        cmp "$t/m.csv" "$t/$deck.csv" && cmp "$t/m.meas" "$t/$deck.meas" || { echo "FAIL: $deck on $n ranks differs"; exit 1; }
        [ "$deck" != opt ] && [ "$deck" != par ] || cmp "$t/m.hist" "$t/$deck.hist" || { echo "FAIL: the search's history on $n ranks differs"; exit 1; }
        mine=$(sed -n 's/^msspice: \([0-9]*\) variants.*/\1/p' "$t/err")
        [ $n -eq 1 ] || [ "$mine" -lt "$serial" ] || { echo "FAIL: $deck: rank 0 solved $mine of $serial variants on $n ranks"; exit 1; }
    done
    echo "$deck: 1, 2 and 3 ranks give the serial bytes (rank 0 solved $mine of $serial variants on 3)"
done
echo pass
