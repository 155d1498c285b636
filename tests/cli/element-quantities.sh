#!/bin/sh
# @name[quantity]: each element's declared quantities against their closed
# forms (an RC current, a port's particle velocity under a known flow, its
# volume per stepped length, a driver's card values and terminal voltage),
# the value kind one column and the point kind two, and the same in .meas.
set -eu
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
cat > "$t/q.cir" <<'EOD'
element quantities
V1 1 0 AC 1
R1 1 2 1k
C1 2 0 1u
I1 0 a AC 1
YPORT p a 0 r=0.02 l={len}
Vd 3 0 AC 2.83
YDRIVER d 3 0 0 r re=6 bl=8 mmd=30m cms=1m rms=1 sd=0.05 xmax=5m
YRADIATOR rad r 0 a=0.1262
.param len=0.1
.step param len list 0.1 0.25
.options validity=off vport=0
.ac list 10 100 1000
.print ac @r1[i] @c1[i] @p[u] @p[volume] @p[length] @p[area] @d[xmax] @d[pe] @d[re] @d[area] @d[vt]
+ mag(@d[q]) u(d) @rad[a] 1e3*mag(@R1[I])
.end
EOD
$MSSPICE run "$t/q.cir" --digits 15 -o "$t/out.csv" 2> "$t/err" && [ ! -s "$t/err" ] || { cat "$t/err"; exit 1; }
python3 - "$t/out.csv" <<'EOP'
import cmath, csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 6, len(rows)
bad = 0
def near(name, got, want, tol=1e-12):
    global bad
    if abs(got - want) > tol * max(1, abs(want)):
        print(f"{name}: {got!r}, want {want!r}"); bad += 1
for r in rows:
    w, length = 2 * math.pi * float(r['freq']), float(r['len'])
    i = 1 / (1e3 + 1 / (1j * w * 1e-6))
    for e in ('r1', 'c1'):
        near(f'real(@{e}[i])', float(r[f'real(@{e}[i])']), i.real)
        near(f'imag(@{e}[i])', float(r[f'imag(@{e}[i])']), i.imag)
    near('1e3*mag(@r1[i])', float(r['1e3*mag(@r1[i])']), 1e3 * abs(i))
    s = math.pi * 0.02 ** 2
    near('real(@p[u])', float(r['real(@p[u])']), 1 / s)   # all of I1's 1 A (m^3/s) through the port
    near('imag(@p[u])', float(r['imag(@p[u])']), 0)
    near('@p[volume]', float(r['@p[volume]']), s * length)
    near('@p[length]', float(r['@p[length]']), length)
    near('@p[area]', float(r['@p[area]']), s)
    for k, v in (('xmax', 5e-3), ('pe', -1), ('re', 6), ('area', 0.05)): near(f'@d[{k}]', float(r[f'@d[{k}]']), v)
    near('real(@d[vt])', float(r['real(@d[vt])']), 2.83)
    near('imag(@d[vt])', float(r['imag(@d[vt])']), 0)
    near('mag(@d[q])', float(r['mag(@d[q])']), 0.05 * float(r['u(d)']))
    near('@rad[a]', float(r['@rad[a]']), 0.1262)
sys.exit(1 if bad else 0)
EOP
# a measure of one
cat > "$t/m.cir" <<'EOD'
measured element quantity
V1 1 0 AC 1
R1 1 2 1k
C1 2 0 1u
.ac list 10 100 1000
.meas ac imax max mag(@r1[i])
.end
EOD
$MSSPICE run "$t/m.cir" --digits 17 --meas "$t/m.csv" -o /dev/null 2> "$t/m.err" || { cat "$t/m.err"; exit 1; }
python3 - "$t/m.csv" <<'EOP'
import csv, math, sys
rows = [r for r in csv.reader(open(sys.argv[1])) if r and not r[0].startswith('#')]
got = float(rows[1][rows[0].index('imax')])
want = abs(1 / (1e3 + 1 / (1j * 2 * math.pi * 1000 * 1e-6)))   # |i| rises with f: its largest at 1 kHz
assert abs(got - want) <= 1e-12 * want, (got, want)
EOP
echo ok
