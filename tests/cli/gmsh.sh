# Gmsh import: the same clamped square plate written as .msh 2.2 and 4.1
# (physical groups: surface "plate", curve "edge") gives the same modes, and
# the first one is Leissa's clamped square plate, lambda^2 = 35.985, within 1%.
set -e
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
python3 - "$t" "$(dirname "$0")" <<'PY'
import sys
d, n, L = sys.argv[1], 24, 0.2
sys.path.insert(0, sys.argv[2])
from square_plate import plate
nodes, quads, lines = plate(n, L)
with open(d + "/p22.msh", "w") as f:
    f.write('$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n2\n1 1 "edge"\n2 2 "plate"\n$EndPhysicalNames\n')
    f.write("$Nodes\n%d\n" % len(nodes) + "".join("%d %.17g %.17g 0\n" % p for p in nodes) + "$EndNodes\n")
    f.write("$Elements\n%d\n" % (len(lines) + len(quads)))
    k = 1
    for a, b in lines: f.write("%d 1 2 1 1 %d %d\n" % (k, a, b)); k += 1
    for q in quads: f.write("%d 3 2 2 1 %d %d %d %d\n" % ((k,) + q)); k += 1
    f.write("$EndElements\n")
with open(d + "/p41.msh", "w") as f:
    f.write('$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n2\n1 1 "edge"\n2 2 "plate"\n$EndPhysicalNames\n')
    f.write("$Entities\n0 1 1 0\n1 0 0 0 0.2 0.2 0 1 1 0\n1 0 0 0 0.2 0.2 0 1 2 0\n$EndEntities\n")
    f.write("$Nodes\n1 %d 1 %d\n2 1 0 %d\n" % (len(nodes), len(nodes), len(nodes)))
    f.write("".join("%d\n" % p[0] for p in nodes) + "".join("%.17g %.17g 0\n" % p[1:] for p in nodes) + "$EndNodes\n")
    f.write("$Elements\n2 %d 1 %d\n" % (len(lines) + len(quads), len(lines) + len(quads)))
    f.write("1 1 1 %d\n" % len(lines) + "".join("%d %d %d\n" % (k + 1, a, b) for k, (a, b) in enumerate(lines)))
    f.write("2 1 3 %d\n" % len(quads) + "".join("%d %d %d %d %d\n" % ((k + 1 + len(lines),) + q) for k, q in enumerate(quads)))
    f.write("$EndElements\n")
PY
# 2.2: the diaphragm material; 4.1: the same aluminium given to the group (e.plate= ...)
printf 'plate\n.model p shell63 (mesh=p22.msh e=70g nu=0.3 rho=2700 t=1m fix=edge:123456 fix=plate:126 drive=plate radiate=plate)\n.end\n' > "$t/p22.cir"
printf 'plate\n.model p shell63 (mesh=p41.msh e.plate=70g nu.plate=0.3 rho.plate=2700 t.plate=1m fix=edge:123456 fix=plate:126 drive=plate radiate=plate)\n.end\n' > "$t/p41.cir"
for v in 22 41; do $MSSPICE modes "$t/p$v.cir" -n 4 -o "$t/m$v.csv" 2> "$t/err$v"; done
cmp "$t/m22.csv" "$t/m41.csv"
python3 - "$t/m22.csv" <<'PY'
import math, sys
rows = open(sys.argv[1]).read().split("\n")[1:]
f1 = float(rows[0].split(",")[1])
E, nu, rho, t, a = 70e9, 0.3, 2700, 1e-3, 0.2
D = E * t ** 3 / (12 * (1 - nu * nu))
want = 35.985 / (2 * math.pi * a * a) * math.sqrt(D / (rho * t))
print("clamped square plate: %.3f Hz, Leissa %.3f Hz" % (f1, want))
assert abs(f1 / want - 1) < 0.01
PY
echo pass
