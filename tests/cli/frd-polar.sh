#!/bin/sh
# Polar sets as the measurement programs write them, read by YFRD files=:
# one driver's horizontal and vertical responses every 10 degrees from -90
# to 90 in VituixCAD's naming ("w hor -10.frd", tab-separated, a header
# row), REW's (one folder a plane, "w_+10deg.txt", '*' comments) and
# ARTA's (0 to 350, the far side as 360 less the angle, "W_H_350.frd",
# semicolons and decimal commas) give the same pressure in every direction,
# and that pressure is the interpolation the manual gives: linear in angle
# on dB and on phase, cos^2 / sin^2 of phi between the planes (at the
# files' own frequencies). Then the
# writers: --format frd and zma read back by YFRD and YTABLE give the same
# curves, a polar family written to "x hor *.frd" is read back as a set.
set -u
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
/usr/bin/python3 - "$t" <<'PY' || exit 1
import math, os, sys
t = sys.argv[1]
for d in ("vx", "rew/hor", "rew/ver", "arta"): os.makedirs(os.path.join(t, d), exist_ok=True)
FS = [20 * 2 ** (k / 6) for k in range(60)]
def lev(f, a, v):   # dB: narrower vertically, falling off axis with frequency
    return 88 - (1.6 if v else 1.0) * (a / 30) ** 2 * math.log2(f / 20) + 2 * math.sin(f / 3000)
def ph(f, a, v):
    return (-0.02 * f - 0.5 * abs(a) - (20 if v else 0) * (a / 90)) % 360 - 180
for a in range(-90, 91, 10):
    for v in (0, 1):
        rows = [(f, lev(f, a, v), ph(f, a, v)) for f in FS]
        with open(os.path.join(t, "vx", "w %s %d.frd" % ("ver" if v else "hor", a)), "w") as o:
            o.write("Freq (Hz)\tSPL (dB)\tPhase (deg)\n")
            for r in rows: o.write("%.6f\t%.6f\t%.6f\n" % r)
        with open(os.path.join(t, "rew", "ver" if v else "hor", "w_%+ddeg.txt" % a), "w") as o:
            o.write("* Measurement data measured by REW V5.20\n* Freq(Hz) SPL(dB) Phase(degrees)\n")
            for r in rows: o.write("%.6f %.6f %.6f\n" % r)
        with open(os.path.join(t, "arta", "W_%s_%03d.frd" % ("V" if v else "H", a % 360)), "w") as o:
            o.write("Freq (Hz);Mag (dB);Phase (deg)\n")
            for r in rows: o.write(("%.6f;%.6f;%.6f\n" % r).replace(".", ","))
PY
dirs="0,0 25,0 -70,0 35,90 -35,90 15,45 40,-135 60,120"
prints=""
for s in vx rew arta; do
    for d in $dirs; do prints="$prints spl($s, angle=${d%,*}, phi=${d#*,}) splp($s, angle=${d%,*}, phi=${d#*,})"; done
done
cat > "$t/d.cir" <<EOD
one driver, three programs' polar sets
V1 1 0 AC 2.83
R1 1 0 8
YFRD vx 1 0 files="$t/vx/w *.frd"
YFRD rew 1 0 files="$t/rew/hor/w_*deg.txt" vfiles="$t/rew/ver/w_*deg.txt"
YFRD arta 1 0 files="$t/arta/W_*.frd"
.ac list 80 640 2560 10240
.print ac $prints
.end
EOD
$MSSPICE run "$t/d.cir" --digits 15 -o "$t/out.csv" 2> "$t/err" && [ ! -s "$t/err" ] || { cat "$t/err"; exit 1; }
/usr/bin/python3 - "$t/out.csv" "$dirs" <<'PY' || exit 1
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
dirs = [tuple(int(x) for x in d.split(",")) for d in sys.argv[2].split()]
def lev(f, a, v): return 88 - (1.6 if v else 1.0) * (a / 30) ** 2 * math.log2(f / 20) + 2 * math.sin(f / 3000)
def ph(f, a, v): return (-0.02 * f - 0.5 * abs(a) - (20 if v else 0) * (a / 90)) % 360 - 180
def plane(f, a, v):   # linear between the 10-degree files, phase to the nearest turn
    lo = math.floor(a / 10) * 10
    w = (a - lo) / 10
    hi = lo + 10 if w else lo
    p1, p2 = ph(f, lo, v), ph(f, hi, v)
    p2 += 360 * round((p1 - p2) / 360)
    return (1 - w) * lev(f, lo, v) + w * lev(f, hi, v), (1 - w) * p1 + w * p2
bad = 0
for r in rows:
    f = float(r["freq"])
    for a, phi in dirs:
        cp, sp = math.cos(math.radians(phi)), math.sin(math.radians(phi))
        lh, ph_h = plane(f, a if cp >= 0 else -a, 0)
        lv, ph_v = plane(f, a if sp >= 0 else -a, 1)
        ph_v += 360 * round((ph_h - ph_v) / 360)
        want_l, want_p = cp * cp * lh + sp * sp * lv, cp * cp * ph_h + sp * sp * ph_v
        for s in ("vx", "rew", "arta"):
            gl, gp = float(r["spl(%s,angle=%d,phi=%d)" % (s, a, phi)]), float(r["splp(%s,angle=%d,phi=%d)" % (s, a, phi)])
            dp = (gp - want_p + 180) % 360 - 180
            if abs(gl - want_l) > 1e-5 or abs(dp) > 1e-5:
                print("%s %g Hz, angle %d phi %d: %.8f dB %.6f deg, want %.8f %.6f" % (s, f, a, phi, gl, gp, want_l, want_p))
                bad += 1
sys.exit(1 if bad else 0)
PY
# the writers, read back: a driver's pressure (.frd) and impedance (.zma)
cat > "$t/drv.cir" <<'EOD'
a woofer on a baffle
V1 1 0 AC 2.83
YDRIVER d 1 0 f 0 re=5.6 le=0.5m bl=7 mmd=14m cms=1m rms=1 a=0.065
YRADIATOR front f 0 a=0.065
.ac dec 24 20 20k
.print ac spl(front) splp(front) zm(v1) zp(v1)
.end
EOD
$MSSPICE run "$t/drv.cir" --format frd -o "$t/drv.frd" || exit 1
$MSSPICE run "$t/drv.cir" --format zma -o "$t/drv.zma" || exit 1
[ "$(sed -n 1p "$t/drv.frd")" = "* msspice: spl(front) of a woofer on a baffle" ] || { head -3 "$t/drv.frd"; exit 1; }
[ "$(sed -n 2p "$t/drv.frd")" = "* Freq(Hz) SPL(dB) Phase(degrees)" ] || exit 1
[ "$(sed -n 2p "$t/drv.zma")" = "* Freq(Hz) Impedance(Ohm) Phase(degrees)" ] || exit 1
awk 'NR > 2 && (NF != 3 || $0 ~ /[^-0-9.e+ ]/) { exit 1 }' "$t/drv.frd" || { echo "a line is not three numbers"; exit 1; }
cat > "$t/back.cir" <<EOD
the woofer from its files
V1 1 0 AC 2.83
YTABLE z 1 0 file=$t/drv.zma
YFRD w 1 0 file=$t/drv.frd
.ac dec 24 20 20k
.print ac spl(w) splp(w) zm(v1) zp(v1)
.end
EOD
$MSSPICE run "$t/drv.cir" --digits 12 -o "$t/a.csv" && $MSSPICE run "$t/back.cir" --digits 12 -o "$t/b.csv" || exit 1
tail -n +2 "$t/a.csv" > "$t/a.body"; tail -n +2 "$t/b.csv" > "$t/b.body"
paste -d, "$t/a.body" "$t/b.body" | awk -F, '{ for (i = 2; i <= 5; i++) { d = $i - $(i + 5); if (d < 0) d = -d;
    if (d > 1e-7 * ($i < 0 ? -$i : $i) + 1e-7) { print NR, i, $i, $(i + 5); bad = 1 } } } END { exit bad }' || exit 1
# a polar family written as a set and read back
cat > "$t/fam.cir" <<EOD
the family
V1 1 0 AC 2.83
R1 1 0 8
YFRD vx 1 0 files="$t/vx/w hor *.frd"
.ac list 100 1k 5k 12k
.print ac spl(vx) spl(vx, angle=10) spl(vx, angle=20) spl(vx, angle=-10)
.end
EOD
mkdir "$t/fam"
$MSSPICE run "$t/fam.cir" --format frd -o "$t/fam/x hor *.frd" || exit 1
ls "$t/fam" | sort > "$t/names"
printf 'x hor -10.frd\nx hor 0.frd\nx hor 10.frd\nx hor 20.frd\n' | cmp -s - "$t/names" || { cat "$t/names"; exit 1; }
sed "s|files=\"$t/vx/w hor \*.frd\"|files=\"$t/fam/x hor *.frd\"|" "$t/fam.cir" > "$t/fam2.cir"
$MSSPICE run "$t/fam.cir" -o "$t/f1.csv" && $MSSPICE run "$t/fam2.cir" -o "$t/f2.csv" && cmp -s "$t/f1.csv" "$t/f2.csv" ||
    { diff "$t/f1.csv" "$t/f2.csv"; exit 1; }
# refusals: several impedances for one .zma, a stepped deck, pressures without a '*'
sed 's/^.print.*/.print ac spl(front) spl(front, r=2)/' "$t/drv.cir" > "$t/two.cir"
$MSSPICE run "$t/two.cir" --format frd -o "$t/x.frd" 2> "$t/err"; [ $? -eq 2 ] || exit 1
grep -q "error: --format frd: the deck prints 2 pressures (spl(front), spl(front,r=2)): name the files with a '\*' in -o" "$t/err" ||
    { cat "$t/err"; exit 1; }
$MSSPICE run "$t/two.cir" --format frd -o "$t/x *.frd" 2> "$t/err"; [ $? -eq 2 ] || exit 1
grep -q "error: --format frd: spl(front) and spl(front,r=2) are at the same angle" "$t/err" || { cat "$t/err"; exit 1; }
sed 's/^.ac.*/.step param v list 1 2\n.ac dec 24 20 20k/' "$t/drv.cir" > "$t/st.cir"
$MSSPICE run "$t/st.cir" --format zma -o "$t/x.zma" 2> "$t/err"; [ $? -eq 2 ] || exit 1
grep -q "a curve file holds one response, and the deck has 2 variants" "$t/err" || { cat "$t/err"; exit 1; }
echo ok
