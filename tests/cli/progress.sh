# The progress line: on a terminal, a run of more than about a second shows
# one updating line (variants done of the total, time spent and left) on
# standard error and erases it at the end; without a terminal nothing is
# written; the CSV is the same either way.
set -e
command -v script > /dev/null || { echo "script (util-linux) not installed: skipped"; echo pass; exit 0; }
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
# 10,000 variants of the vented microspeaker: a few seconds
sed -e 's/^Xorig 1 vented ap=1.785m lp=28m vb=3e-6/.param vb=3e-6\nXorig 1 vented ap=1.785m lp=28m vb={vb}/' \
    -e 's/validity=note/validity=off/' -e 's/vport=40/vport=0/' -e 's/^\.ac .*/.ac lin 200 20 20k\n.step param vb 1e-6 100.99e-6 0.01e-6\n.meas ac z400 FIND zm(v1) AT=400/' \
    netlists/microspeaker-vented.cir > "$t/deck.cir"
script -qec "$MSSPICE run $t/deck.cir --meas $t/tty.csv -o /dev/null" "$t/typescript" > /dev/null 2>&1
$MSSPICE run "$t/deck.cir" --meas "$t/pipe.csv" -o /dev/null 2> "$t/err"
cmp "$t/tty.csv" "$t/pipe.csv"
[ "$(wc -l < "$t/pipe.csv")" -eq 10001 ]
[ ! -s "$t/err" ] || { echo "stderr without a terminal:"; cat "$t/err"; exit 1; }
tr '\r' '\n' < "$t/typescript" > "$t/lines"
grep -Eq '^msspice: [0-9]+/10000 variants, [0-9.]+ s' "$t/lines" || { cat -v "$t/typescript"; exit 1; }
# erased at the end: the last thing written is a carriage return and erase-line
grep -q "$(printf '\r\033\\[K')" "$t/typescript"
# an FEA study: the line names the variant whose FEA runs and, from the
# second on, the time left at the mean of the ones done
cat > "$t/fea.cir" <<'EOD'
three domes
.param hd=0.5m
.model dia shell63 (hdome={hd} ncorr=0)
I1 0 m AC 1
YZFEA zms m 0 model=dia
.ac dec 20 20 20k
.step param hd list 0.4m 0.5m 0.6m 0.7m
.print ac vm(m)
.end
EOD
script -qec "$MSSPICE run $t/fea.cir --no-cache -j 1 -o /dev/null" "$t/typescript2" > /dev/null 2>&1
tr '\r' '\n' < "$t/typescript2" > "$t/lines2"
grep -Eq '^msspice: FEA of variant [1-4]/4 \(solve [1-4]: (mesh and matrices|modes|response)\), [0-9.]+ s' "$t/lines2" ||
    { echo "no FEA progress line:"; cat -v "$t/typescript2"; exit 1; }
grep -Eq '^msspice: FEA of variant [2-4]/4 .*, at most [0-9]+ s left' "$t/lines2" ||
    { echo "no time left in the FEA phase:"; cat -v "$t/typescript2"; exit 1; }
# -j 2: the four models in two worker processes, counted as they end
script -qec "$MSSPICE run $t/fea.cir --no-cache -j 2 -o /dev/null" "$t/typescript3" > /dev/null 2>&1
tr '\r' '\n' < "$t/typescript3" > "$t/lines3"
grep -Eq '^msspice: FEA of 4 models in 2 worker processes, [0-3] done, [0-9.]+ s' "$t/lines3" ||
    { echo "no workers' progress line:"; cat -v "$t/typescript3"; exit 1; }
echo pass
