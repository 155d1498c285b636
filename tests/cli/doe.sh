#!/bin/sh
# .doe: the runs are the array's rows with the factors' level values; the
# Taguchi analysis (level means, S/N, ranges, ranks, the predicted optimum
# and its confirmation run) equals a hand calculation here on a synthetic
# response with an interaction; sn=smaller and nominal:T; a full factorial;
# the same analysis for 1 and 2 threads; bad .doe lines are errors.
set -eu
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
cat > "$t/l9.cir" <<'EOD'
synthetic L9
.param a=1 b=1 c=1 e=1
V1 1 0 AC 1
R1 1 0 {a}
.ac lin 1 100 100
.print ac vm(1)
.meas ac y PARAM={5 + a + 2*b*b + c*e}
.meas ac z PARAM={3 - 0.5*a + b/c}
.doe taguchi L9 a=1,2,3 b=0.5,1,1.5 c=1,2,3 e=2,1,0.5 SNSENSE
.end
EOD
for sense in larger smaller nominal:4 "larger sn.z=smaller"; do
    sed "s/SNSENSE/sn=$sense/" "$t/l9.cir" > "$t/d.cir"
    OMP_NUM_THREADS=1 $MSSPICE run "$t/d.cir" --meas "$t/runs.csv" --doe "$t/doe.csv" -o /dev/null --digits 16
    OMP_NUM_THREADS=2 $MSSPICE run "$t/d.cir" --doe "$t/doe2.csv" -o /dev/null --digits 16
    cmp "$t/doe.csv" "$t/doe2.csv"
    python3 - "$t/runs.csv" "$t/doe.csv" "$sense" <<'PY'
import csv, math, sys
runs = list(csv.DictReader(open(sys.argv[1])))
spec = sys.argv[3].split()
senses = {"y": spec[0], "z": spec[0]}
for s in spec[1:]:
    senses[s[3:s.index("=")]] = s[s.index("=") + 1:]
L9 = [[1,1,1,1],[1,2,2,2],[1,3,3,3],[2,1,2,3],[2,2,3,1],[2,3,1,2],[3,1,3,2],[3,2,1,3],[3,3,2,1]]
levels = {"a": [1, 2, 3], "b": [0.5, 1, 1.5], "c": [1, 2, 3], "e": [2, 1, 0.5]}
facs = ["a", "b", "c", "e"]
assert len(runs) == 9
for r, row in enumerate(runs):
    assert int(float(row["run"])) == r + 1
    for k, f in enumerate(facs):
        assert float(row[f]) == levels[f][L9[r][k] - 1], (r, f)
def sn(y):
    if sense == "larger": return 20 * math.log10(y)
    if sense == "smaller": return -20 * math.log10(abs(y))
    return -20 * math.log10(abs(y - 4))
sections = {}
for part in open(sys.argv[2]).read().split("\n\n"):
    lines = [l for l in part.splitlines() if not l.startswith("#")]
    sections[lines[0]] = list(csv.DictReader(lines))
se = sections["response,sense,target"]
me = sections["response,factor,level,value,mean,sn"]
rk = sections["response,factor,range,rank,best_level"]
op = [v for k, v in sections.items() if k.startswith("response,a,b,c,e,")][0]
names = {"larger": "larger-the-better", "smaller": "smaller-the-better", "nominal:4": "nominal-the-best"}
for r in se:
    assert r["sense"] == names[senses[r["response"]]], (r, senses)
def close(a, b, what):
    if not abs(a - b) <= 1e-12 * max(1, abs(b)):
        sys.exit("%s (%s): %.17g vs hand %.17g" % (what, sense, a, b))
for resp in ("y", "z"):
    sense = senses[resp]
    y = [float(row[resp]) for row in runs]
    grand, gsn = sum(y) / 9, sum(sn(v) for v in y) / 9
    pred = grand
    best = {}
    for k, f in enumerate(facs):
        m = [sum(y[r] for r in range(9) if L9[r][k] == l) / 3 for l in (1, 2, 3)]
        s = [sum(sn(y[r]) for r in range(9) if L9[r][k] == l) / 3 for l in (1, 2, 3)]
        for l in range(3):
            got = [row for row in me if row["response"] == resp and row["factor"] == f and int(row["level"]) == l + 1][0]
            close(float(got["value"]), levels[f][l], "level value")
            close(float(got["mean"]), m[l], "%s %s level %d mean" % (resp, f, l + 1))
            close(float(got["sn"]), s[l], "%s %s level %d S/N" % (resp, f, l + 1))
        b = max(range(3), key=lambda l: (s[l], -l))
        best[f] = b
        r = [row for row in rk if row["response"] == resp and row["factor"] == f][0]
        close(float(r["range"]), max(s) - min(s), "%s %s range" % (resp, f))
        assert int(r["best_level"]) == b + 1, (resp, f, r["best_level"], b + 1)
        pred += m[b] - grand
    ranges = {f: float([row for row in rk if row["response"] == resp and row["factor"] == f][0]["range"]) for f in facs}
    order = sorted(facs, key=lambda f: (-ranges[f], facs.index(f)))
    for f in facs:
        assert int([row for row in rk if row["response"] == resp and row["factor"] == f][0]["rank"]) == order.index(f) + 1
    o = [row for row in op if row["response"] == resp][0]
    close(float(o["predicted"]), pred, "%s predicted" % resp)
    a, b, c, e = (levels[f][best[f]] for f in facs)
    for f in facs:
        close(float(o[f]), levels[f][best[f]], "%s optimum %s" % (resp, f))
    conf = 5 + a + 2 * b * b + c * e if resp == "y" else 3 - 0.5 * a + b / c
    close(float(o["confirmed"]), conf, "%s confirmation run" % resp)
print("L9 analysis (%s) equals the hand calculation" % sys.argv[3])
PY
done
# a full factorial: every combination, the first factor slowest
sed -e 's/^\.doe .*/.doe full a=1,2 b=0.5,1,1.5/' "$t/l9.cir" > "$t/full.cir"
$MSSPICE run "$t/full.cir" --meas "$t/full.csv" -o /dev/null 2> /dev/null
[ "$(tail -n +2 "$t/full.csv" | cut -d, -f2,3 | tr '\n' ' ')" = "1.000000000e+00,5.000000000e-01 1.000000000e+00,1.000000000e+00 1.000000000e+00,1.500000000e+00 2.000000000e+00,5.000000000e-01 2.000000000e+00,1.000000000e+00 2.000000000e+00,1.500000000e+00 " ]
# bad lines
bad() {   # $1: the .doe line, $2: the message
    sed "s/^\.doe .*/$1/" "$t/l9.cir" > "$t/bad.cir"
    st=0; $MSSPICE run "$t/bad.cir" -o /dev/null 2> "$t/err" || st=$?
    [ $st -eq 2 ] && grep -q "$2" "$t/err" || { echo "'$1': no '$2'"; cat "$t/err"; exit 1; }
}
bad '.doe taguchi L12 a=1,2' 'needs an array: L4, L8, L9, L16, L18 or L27'
bad '.doe taguchi L9 a=1,2 b=1,2,3' "factor 'a' is column 1 of L9, which has 3 levels; 2 given"
bad '.doe taguchi L4 a=1,2 b=1,2 c=1,2 e=1,2' "L4 has 3 columns: factor 'e' has none"
bad '.doe taguchi L9 a=1,2,3 sn=best' 'sn must be larger, smaller or nominal:TARGET'
bad '.doe fractional a=1,2' "unknown .doe kind 'fractional'"
bad '.doe full a=1' "factor 'a' needs at least two levels"
bad '.doe full a=1,2 sn.w=smaller' "sn.w: the deck has no measure 'w'"
sed -e 's/^\.doe .*/.doe full a=1,2\n.step param b list 1 2/' "$t/l9.cir" > "$t/both.cir"
st=0; $MSSPICE run "$t/both.cir" -o /dev/null 2> "$t/err" || st=$?
[ $st -eq 2 ] && grep -q '.step and .doe do not go together' "$t/err"
echo pass
