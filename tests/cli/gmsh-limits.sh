#!/bin/sh
# Gmsh import without fixed limits, each past the old one: an MSH 4.1 curve
# in two physical groups joins both; group names longer than 47 characters
# that share their first 47 stay apart; 70 physical names and 70 sets; a
# 5000-character name (a line past 4096 bytes); MSH 2.2 element lines with
# 20 tags. The clamped square plate (Leissa, lambda^2 = 35.985) is the check.
set -eu
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
python3 - "$t" "$(dirname "$0")" <<'PY'
import sys
d, n, L = sys.argv[1], 16, 0.2
sys.path.insert(0, sys.argv[2])
from square_plate import plate
nodes, quads, lines = plate(n, L)
long_a = "g" * 50 + "_edge"      # the whole boundary
long_b = "g" * 50 + "_bottom"    # the bottom side only: same first 47 characters
huge = "h" * 5000                # a physical name longer than any fixed line buffer
nodes_txt = "".join("%d\n" % p[0] for p in nodes) + "".join("%.17g %.17g 0\n" % p[1:] for p in nodes)

# 4.1: curve 1 (the boundary) is in "xedges", "clamped", long_a and huge; curve 2 (bottom) in long_b;
# 70 point groups p0..p69, all on point entity 1
names = [(1, 1, "xedges"), (1, 2, "clamped"), (1, 3, long_a), (1, 4, long_b), (1, 5, huge), (2, 6, "plate")]
names += [(0, 10 + k, "p%d" % k) for k in range(70)]
with open(d + "/p41.msh", "w") as f:
    f.write("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n%d\n" % len(names))
    f.write("".join('%d %d "%s"\n' % x for x in names) + "$EndPhysicalNames\n")
    f.write("$Entities\n1 2 1 0\n")
    f.write("1 0 0 0 70 " + " ".join(str(10 + k) for k in range(70)) + "\n")
    f.write("1 0 0 0 0.2 0.2 0 4 1 2 3 5 0\n2 0 0 0 0.2 0 0 1 4 0\n1 0 0 0 0.2 0.2 0 1 6 0\n$EndEntities\n")
    f.write("$Nodes\n2 %d 1 %d\n0 1 0 1\n%d\n0 0 0\n2 1 0 %d\n" % (len(nodes) + 1, len(nodes) + 1, len(nodes) + 1, len(nodes)))
    f.write(nodes_txt + "$EndNodes\n")
    bottom = lines[:n]
    ne = 1 + len(lines) + len(bottom) + len(quads)
    f.write("$Elements\n4 %d 1 %d\n" % (ne, ne))
    f.write("0 1 15 1\n1 %d\n" % (len(nodes) + 1))
    f.write("1 1 1 %d\n" % len(lines) + "".join("%d %d %d\n" % (k + 2, a, b) for k, (a, b) in enumerate(lines)))
    f.write("1 2 1 %d\n" % len(bottom) + "".join("%d %d %d\n" % (k + 2 + len(lines), a, b) for k, (a, b) in enumerate(bottom)))
    k0 = 2 + len(lines) + len(bottom)
    f.write("2 1 3 %d\n" % len(quads) + "".join("%d %d %d %d %d\n" % ((k + k0,) + q) for k, q in enumerate(quads)))
    f.write("$EndElements\n")

# 2.2 with 20 tags on every element line (physical, elementary, then partitions)
tags = lambda ph: "20 %d 1 " % ph + " ".join(["3"] * 18)
with open(d + "/p22.msh", "w") as f:
    f.write('$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n2\n1 1 "edge"\n2 2 "plate"\n$EndPhysicalNames\n')
    f.write("$Nodes\n%d\n" % len(nodes) + "".join("%d %.17g %.17g 0\n" % p for p in nodes) + "$EndNodes\n")
    f.write("$Elements\n%d\n" % (len(lines) + len(quads)))
    k = 1
    for a, b in lines: f.write("%d 1 %s %d %d\n" % (k, tags(1), a, b)); k += 1
    for q in quads: f.write("%d 3 %s %d %d %d %d\n" % ((k, tags(2)) + q)); k += 1
    f.write("$EndElements\n")
open(d + "/names", "w").write("%s\n%s\n%s\n" % (long_a, long_b, huge))
PY
long_a=$(sed -n 1p "$t/names"); long_b=$(sed -n 2p "$t/names"); huge=$(sed -n 3p "$t/names")
mat='e=70g nu=0.3 rho=2700 t=1m fix=plate:126 drive=plate radiate=plate'
f1() {   # $1 = mesh, $2 = clamped group: the first mode, Hz
    printf 'plate\n.model p shell63 (mesh=%s %s fix=%s:123456)\n.end\n' "$1" "$mat" "$2" > "$t/d.cir"
    $MSSPICE modes "$t/d.cir" -n 1 -o "$t/m.csv" 2> "$t/err" || { cat "$t/err" >&2; return 1; }
    sed -n 2p "$t/m.csv" | cut -d, -f2
}
leissa=$(python3 -c "
import math
D = 70e9 * 1e-3 ** 3 / (12 * (1 - 0.09))
print(35.985 / (2 * math.pi * 0.04) * math.sqrt(D / 2.7))")
near() { python3 -c "import sys; a, b = float(sys.argv[1]), float(sys.argv[2]); sys.exit(abs(a / b - 1) > 0.02)" "$1" "$2"; }
a=$(f1 p41.msh xedges) && near "$a" "$leissa" || { echo "xedges: $a vs $leissa"; exit 1; }
b=$(f1 p41.msh clamped) && [ "$b" = "$a" ] || { echo "clamped (the curve's second group): $b vs $a"; exit 1; }
c=$(f1 p41.msh "$long_a") && [ "$c" = "$a" ] || { echo "long name: $c vs $a"; exit 1; }
e=$(f1 p41.msh "$huge") && [ "$e" = "$a" ] || { echo "5000-character name: $e vs $a"; exit 1; }
# the bottom side alone clamps a cantilever: far below the plate clamped all round
c2=$(f1 p41.msh "$long_b") && python3 -c "import sys; sys.exit(not float('$c2') < 0.5 * float('$a'))" ||
    { echo "two long names sharing 47 characters merged: $c2 vs $a"; exit 1; }
# group 69 of 70 point groups exists (a clamped corner point alone leaves a free plate: modes, no error)
printf 'plate\n.model p shell63 (mesh=p41.msh %s fix=p69:123456 fix=xedges:3)\n.end\n' "$mat" > "$t/d.cir"
$MSSPICE modes "$t/d.cir" -n 1 -o /dev/null 2> "$t/err" || { cat "$t/err"; exit 1; }
g=$(f1 p22.msh edge) && near "$g" "$leissa" || { echo "2.2 with 20 tags: $g vs $leissa"; exit 1; }
echo "pass: clamped plate $a Hz (Leissa $leissa), bottom-clamped $c2 Hz"
