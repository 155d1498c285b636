#!/bin/sh
# The distinct FEA models of a .step or .doe solved side by side in worker
# processes (-j N) give the serial run's bytes: at -j 1, 2 and 3 the same
# output (--digits 17) and the same standard error (the coarse mesh's and
# the warped elements' warnings, which the solves make in the workers, in
# the serial run's order), the same FEA solve count (--stats), with a cold
# cache, with --no-cache (no entry written), on a warm cache (no solve) and
# with one entry damaged (its warning, one solve); a variant whose model
# fails to build in a worker gives the serial run's error, note and exit
# status; a worker killed mid-solve is an error naming its signal, not a
# hang; the run killed leaves no worker behind. The solves' results are
# the serial run's, which tests/fea checks against plate theory and
# CalculiX.
set -eu
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
# a coarse microspeaker (a tenth of a second a model), corrugated where cd > 0
cat > "$t/step.cir" <<'EOD'
coarse microspeakers stepped over thickness, dome height and corrugation
.param tt=29u hd=0.5m nco=0
.model dia shell63 (hdome={hd} t={tt} ncorr={nco} corrdepth=0.3m nsec=4 ndome=2 nroll=2 ncoil=2 ncirc=16)
V1 1 0 AC 2
Re 1 2 7.76
YGYRATOR bl 2 0 m1 0 r=0.54
YZFEA2 zms m1 0 m2 0 model=dia
YTRANSFORMER sd m2 0 f 0 n=60u
YRADIATOR rad f 0 a=6.2m model=baffle
.ac dec 10 100 20k
.step param tt list 26u 30u 26u
.step param hd list 0.3m 0.5m
.step param nco list 0 8
.print ac zm(v1) spl(rad, r=0.05)
.end
EOD
# runs DECK at -j 1, 2, 3 (extra arguments after), each on a cache at one
# path ($t/cache: a copy of $t/cache.seed if that exists, else empty), kept
# after as $t/cache.J; files $t/out.J, $t/err.J, $t/st.J
runs() {
    deck=$1; shift
    for j in 1 2 3; do
        rm -rf "$t/cache" "$t/cache.$j"
        if [ -d "$t/cache.seed" ]; then cp -r "$t/cache.seed" "$t/cache"; fi
        st=0
        MSSPICE_CACHE="$t/cache" $MSSPICE run "$deck" -j $j --digits 17 -o - "$@" > "$t/out.$j" 2> "$t/err.$j" || st=$?
        echo $st > "$t/st.$j"
        if [ -d "$t/cache" ]; then mv "$t/cache" "$t/cache.$j"; fi
    done
}
same() {   # the three runs alike, byte for byte
    for j in 2 3; do
        cmp "$t/out.1" "$t/out.$j" || { echo "stdout of -j $j differs from -j 1"; exit 1; }
        cmp "$t/err.1" "$t/err.$j" || { echo "stderr of -j $j differs:"; diff "$t/err.1" "$t/err.$j" | head; exit 1; }
        cmp "$t/st.1" "$t/st.$j" || { echo "exit status of -j $j differs"; exit 1; }
    done
}
# cold cache: 8 distinct models (26u twice); each run writes 8 entries
runs "$t/step.cir"
same
[ "$(cat "$t/st.1")" = 0 ]
[ "$(grep -c '^#\|^[0-9]' "$t/out.1" || true)" -gt 0 ] || [ -s "$t/out.1" ]
grep -q 'warning: model .dia.: the mesh is coarse' "$t/err.1"
grep -q 'warning: model .dia.: [0-9]* elements are warped' "$t/err.1"
for j in 1 2 3; do [ "$(ls "$t/cache.$j" | wc -l)" -eq 8 ]; done
for j in 1 2 3; do MSSPICE_CACHE="$t/cold.$j" $MSSPICE run "$t/step.cir" -j $j --stats -o /dev/null 2>&1; done |
    sed -n 's/.* \([0-9]*\) FEA solves.*/\1/p' > "$t/n"
[ "$(sort -u "$t/n")" = 8 ] || { cat "$t/n"; exit 1; }

# --no-cache: the same bytes as the cold runs, nothing written
cp "$t/out.1" "$t/cold.out"; cp "$t/err.1" "$t/cold.err"
runs "$t/step.cir" --no-cache
same
cmp "$t/out.1" "$t/cold.out"
cmp "$t/err.1" "$t/cold.err"
for j in 1 2 3; do [ ! -e "$t/cache.$j" ] || [ "$(ls "$t/cache.$j" | wc -l)" -eq 0 ]; done

# a warm cache: the same bytes, no solve
cp -r "$t/cold.1" "$t/cache.seed"
runs "$t/step.cir"
same
cmp "$t/out.1" "$t/cold.out"
for j in 1 2 3; do MSSPICE_CACHE="$t/cache.$j" $MSSPICE run "$t/step.cir" -j $j --stats -o /dev/null 2>&1; done |
    sed -n 's/.* \([0-9]*\) FEA solves.*/\1/p' > "$t/n"
[ "$(sort -u "$t/n")" = 0 ] || { cat "$t/n"; exit 1; }

# one entry damaged (cut short): its warning in every run, at its place, one solve
e=$(ls "$t/cache.seed" | sed -n 3p)
head -c 100 "$t/cache.seed/$e" > "$t/cut" && mv "$t/cut" "$t/cache.seed/$e"
runs "$t/step.cir"
same
cmp "$t/out.1" "$t/cold.out"
[ "$(grep -c 'FEA cache entry .* is damaged (it is cut short)' "$t/err.1")" -eq 1 ]
for j in 1 2 3; do
    rm -rf "$t/cache.$j"; cp -r "$t/cache.seed" "$t/cache.$j"
    MSSPICE_CACHE="$t/cache.$j" $MSSPICE run "$t/step.cir" -j $j --stats -o /dev/null 2>&1
done | sed -n 's/.* \([0-9]*\) FEA solves.*/\1/p' > "$t/n"
[ "$(sort -u "$t/n")" = 1 ] || { cat "$t/n"; exit 1; }
rm -rf "$t/cache.seed"

# the third variant's model fails to build (d = r: a flipped normal) in a
# worker: the serial run's error and note, exit status 2
sed -e 's/^.step param.*//' -e 's/ nsec=4/ d={dd} nsec=4/' -e 's/^.param tt=29u/.param dd=3m tt=29u/' \
    -e 's/^.print/.step param dd list 3m 2m 7.7m 2.5m\n.print/' "$t/step.cir" > "$t/bad.cir"
runs "$t/bad.cir" --no-cache
same
[ "$(cat "$t/st.1")" = 2 ]
grep -q "bad.cir:3:8: error: model 'dia': element [0-9]*'s normal is flipped" "$t/err.1"
grep -q "note: in variant dd=0.0077" "$t/err.1"

# a .doe over the diaphragm's factors
sed -e 's/^.step param.*//' \
    -e 's/^.print/.doe taguchi L9 tt=26u,29u,32u hd=0.3m,0.5m,0.7m nco=0,4,8 sn=larger\n.print/' \
    "$t/step.cir" > "$t/doe.cir"
runs "$t/doe.cir" --no-cache
same
[ "$(cat "$t/st.1")" = 0 ]

# a worker killed mid-solve: an error naming the signal, exit 2, promptly
cat > "$t/slow.cir" <<'EOD'
two default microspeakers (seconds each)
.param tt=29u
.model dia shell63 (t={tt})
V1 1 0 AC 2
R1 1 2 7.76
YZFEA2 zms 2 0 0 0 model=dia
.ac dec 10 100 20k
.step param tt list 28u 30u
.print ac im(v1)
.end
EOD
MSSPICE_CACHE="$t/slow" $MSSPICE run "$t/slow.cir" -j 2 -o /dev/null 2> "$t/kill.err" &
pid=$!
w=
for i in $(seq 100); do
    w=$(pgrep -P $pid | head -1 || true)
    [ -n "$w" ] && break
    sleep 0.1
done
[ -n "$w" ] || { echo "no worker started"; exit 1; }
kill -KILL "$w"
st=0; wait $pid || st=$?
[ $st = 2 ] || { echo "exit $st after a worker was killed"; cat "$t/kill.err"; exit 1; }
grep -q "error: model 'dia': its FEA solve (in a worker process of the run) ended by signal 9" "$t/kill.err" ||
    { cat "$t/kill.err"; exit 1; }

# the run killed: its workers end with it
MSSPICE_CACHE="$t/slow2" $MSSPICE run "$t/slow.cir" -j 2 -o /dev/null 2> /dev/null &
pid=$!
w=
for i in $(seq 100); do
    w=$(pgrep -P $pid | tr '\n' ' ' || true)
    [ -n "$w" ] && break
    sleep 0.1
done
[ -n "$w" ] || { echo "no worker started"; exit 1; }
kill -TERM $pid
wait $pid || true
for i in $(seq 50); do
    left=0
    for p in $w; do kill -0 "$p" 2> /dev/null && left=1; done
    [ $left = 0 ] && break
    sleep 0.1
done
[ $left = 0 ] || { echo "workers $w outlived the run"; exit 1; }
cat "$t/kill.err"
echo "-j 1, 2, 3 alike: cold, --no-cache, warm, damaged entry, a failing model, .doe; a killed worker is an error"
