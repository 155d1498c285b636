# msspice modes --png draws each printed mode (PREFIX-modeK.png: a PNG per
# mode), --ods F,F the operating deflection shapes per unit drive force
# (PREFIX-ods-FHz.png) and, with --vtk, writes them beside the modes as
# real and imaginary parts. A clamped disc under a uniform pressure drive at
# 10 Hz (far below its first mode, 3.1 kHz) deflects as the static plate:
# its centre at q a^4 / (64 D), q the unit force over the area (Timoshenko
# & Woinowsky-Krieger sec. 62), within 1 %; its imaginary part (the loss)
# is small. --ods without --png or --vtk is an error.
set -e
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
cat > "$t/d.cir" <<'EOD'
disc
.model p shell63 (geometry=disc a=20m e=70g nu=0.3 rho=2700 t=0.5m nc=12 nr=12 eta=0.01)
.end
EOD
$MSSPICE modes "$t/d.cir" -n 3 --png "$t/pic" --ods 10,4k --vtk "$t/d.vtu" -o "$t/m.csv" 2> "$t/err"
for f in pic-mode1 pic-mode2 pic-mode3 pic-ods-10Hz pic-ods-4000Hz; do
    [ -s "$t/$f.png" ] || { echo "no $f.png"; cat "$t/err"; exit 1; }
    head -c 8 "$t/$f.png" | od -An -c | grep -q 'P   N   G' || { echo "$f.png is not a PNG"; exit 1; }
done
python3 - "$t/d.vtu" <<'PY'
import math, sys, xml.etree.ElementTree as ET
piece = ET.parse(sys.argv[1]).getroot().find("UnstructuredGrid/Piece")
names = [a.get("Name") for a in piece.findall("PointData/DataArray")]
assert names[:3] == ["mode1_%s" % names[0].split("_")[1], names[1], names[2]] and names[0].startswith("mode1_"), names
assert names[3:] == ["ods_10Hz_re", "ods_10Hz_im", "ods_4000Hz_re", "ods_4000Hz_im"], names
pts = [float(x) for x in piece.find("Points/DataArray").text.split()]
centre = min(range(len(pts) // 3), key=lambda i: math.hypot(pts[3 * i], pts[3 * i + 1]))
field = lambda n: [float(x) for x in piece.find("PointData/DataArray[@Name='%s']" % n).text.split()]
re_, im_ = field("ods_10Hz_re"), field("ods_10Hz_im")
E, nu, t, a = 70e9, 0.3, 0.5e-3, 0.02
D = E * t ** 3 / (12 * (1 - nu * nu))
want = (1 / (math.pi * a * a)) * a ** 4 / (64 * D)
got = re_[3 * centre + 2]
assert abs(got / want - 1) < 0.01, (got, want)
assert abs(im_[3 * centre + 2]) < 0.02 * abs(got), im_[3 * centre + 2]
print("centre at 10 Hz: %.6g m per N (static plate %.6g)" % (got, want))
PY
if $MSSPICE modes "$t/d.cir" --ods 1k 2> "$t/err2"; then echo "--ods alone should fail"; exit 1; fi
grep -q "error: --ods draws its shapes with --png PREFIX or writes them with --vtk FILE" "$t/err2"
echo pass
