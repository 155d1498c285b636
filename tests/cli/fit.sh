#!/bin/sh
# msspice fit as a user runs it: a woofer's free-air and added-mass curves
# (from msspice, noise-free) give a .subckt whose YDRIVER, placed with X,
# has the original's impedance within 1e-6; --curves writes the measured
# and fitted curves that msspice plot draws; bad uses give their messages.
set -eu
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
drv="re=5.6 le=0.4e-3 model=lr2 l2=0.35e-3 r2=6 bl=6.8 mmd=%s cms=1.1e-3 rms=1.3 sd=0.013"
for m in 16e-3 26e-3; do
    printf "woofer\nV1 1 0 AC 1\nYDRIVER d 1 0 0 0 $drv\n.ac oct 48 10 10k\n.print ac zm(v1) zp(v1)\n.end\n" "$m" > "$t/$m.cir"
    $MSSPICE run "$t/$m.cir" --digits 12 -o "$t/$m.csv"
    { echo "* Freq(Hz) Impedance(ohms) Phase(degrees)"; tail -n +2 "$t/$m.csv" | tr ',' ' '; } > "$t/$m.zma"
done
$MSSPICE fit "$t/16e-3.zma" --mass 10m "$t/26e-3.zma" --sd 13000u --coil lr2 --subckt "$t/w.lib" --name w65 \
    --curves "$t/curves.csv" -o "$t/report.csv"
grep -q '^\.subckt w65 ep em front rear$' "$t/w.lib" && grep -q '^YDRIVER d ep em front rear re=' "$t/w.lib"
grep -q '^mms,1.6000000' "$t/report.csv" && grep -q '^bl,6.800000' "$t/report.csv"
# the mms the fit gives includes the air load, which YDRIVER removes where
# the sides are loaded: grounded sides here as in the measurement, so mmd
sed 's/ mms=/ mmd=/' "$t/w.lib" > "$t/wd.lib"
printf "check\n.include wd.lib\nV1 1 0 AC 1\nX1 1 0 0 0 w65\nV2 2 0 AC 1\nYDRIVER d 2 0 0 0 $drv\n.ac dec 50 10 10k\n.print ac zm(v1) zp(v1) zm(v2) zp(v2)\n.end\n" 16e-3 > "$t/check.cir"
$MSSPICE run "$t/check.cir" --digits 12 -o "$t/check.csv"
python3 - "$t/check.csv" <<'EOP'
import csv, sys
for r in csv.DictReader(open(sys.argv[1])):
    a, b = float(r['zm(v1)']), float(r['zm(v2)'])
    assert abs(a / b - 1) < 1e-6 and abs(float(r['zp(v1)']) - float(r['zp(v2)'])) < 1e-4, (r['freq'], a, b)
print("the fitted YDRIVER has the original's impedance")
EOP
head -1 "$t/curves.csv" | grep -qx 'freq,zm(measured),zp(measured),zm(fit),zp(fit),residual'
$MSSPICE plot "$t/curves.csv" -o "$t/c.png" --script "$t/c.gp"
python3 tests/cli/plot_drawn.py "$t/c.gp" "$t/curves.csv"
# --plot draws them itself, through a temporary file in $TMPDIR that it removes
mkdir "$t/tmpdir"
TMPDIR=$t/tmpdir $MSSPICE fit "$t/16e-3.zma" --coil lr2 --plot "$t/fit.png" > /dev/null
head -c 8 "$t/fit.png" | od -An -c | grep -q 'P   N   G'
[ -z "$(ls -A "$t/tmpdir")" ] || { echo "left in TMPDIR: $(ls -A "$t/tmpdir")"; exit 1; }
# LR-2 data fitted with the default coil: a warning naming the model that fits and both residuals;
# with lr2 none; a vented box's curve fits no free-air model: a warning that the residual is far above the noise
$MSSPICE fit "$t/16e-3.zma" -o /dev/null 2> "$t/err"
grep -q "16e-3.zma: warning: the coil model lr2 fits the curve markedly better: residual .* % against 3\.[0-9]* % with --coil le (the data's noise: .* %): fit again with --coil lr2" "$t/err" ||
    { echo "no better-model warning"; cat "$t/err"; exit 1; }
$MSSPICE fit "$t/16e-3.zma" --coil lr2 -o /dev/null 2> "$t/err"
[ ! -s "$t/err" ] || { cat "$t/err"; exit 1; }
printf 'v\nV1 in 0 AC 1\nYDRIVER w in 0 front rear re=5.6 le=1.2m bl=12 mms=60m cms=0.4m rms=2 sd=0.05\nYRADIATOR air front 0 a={sqrt(0.05/pi)}\nYCAVITY box rear 0 v=60m\nYPORT vent rear 0 r=50m l=0.2\n.ac oct 48 10 2k\n.print ac zm(v1) zp(v1)\n.end\n' > "$t/vb.cir"
$MSSPICE run "$t/vb.cir" --digits 12 -o "$t/vb.csv" 2> /dev/null
{ echo "* Freq(Hz) Impedance(ohms) Phase(degrees)"; tail -n +2 "$t/vb.csv" | tr ',' ' '; } > "$t/vb.zma"
$MSSPICE fit "$t/vb.zma" -o /dev/null 2> "$t/err"
grep -q "vb.zma: warning: the fit's residual, .* %, is well above the data's noise, .* %, and no coil model does better" "$t/err" ||
    { echo "no residual warning"; cat "$t/err"; exit 1; }
# bad uses
bad() {   # $1 = the message, then the arguments
    want=$1; shift
    st=0; $MSSPICE fit "$@" > "$t/out" 2> "$t/err" || st=$?
    [ $st -eq 2 ] && grep -qF -- "$want" "$t/err" || { echo "fit $*: exit $st"; cat "$t/err"; exit 1; }
}
printf '10 6 0\n100 6 0\n1000 6 0\n10000 6 0\n' > "$t/flat.zma"
bad "flat.zma: error: no resonance peak in the curve" "$t/flat.zma"
bad "msspice: error: --subckt needs the absolute parameters: a second measurement, --mass or --box" "$t/16e-3.zma" --subckt "$t/x.lib"
bad "msspice: error: the absolute parameters need the diaphragm's area: --sd M2 or --a M" "$t/16e-3.zma" --mass 0.01 "$t/26e-3.zma"
bad "msspice: error: --coil takes le, rle, lr2 or semi, got 'foo'" "$t/16e-3.zma" --coil foo
bad "msspice: error: --range takes LO:HI in Hz, 0 < LO < HI, got '100'" "$t/16e-3.zma" --range 100
bad "error: the fitting range 40 to 41 Hz holds 2 points around fs" "$t/16e-3.zma" --range 40:41
bad "msspice: error: --mass needs a mass in kg and the loaded curve's file" "$t/16e-3.zma" --mass 0.01
bad "error: the loaded fit's fs is not below the free-air fs" "$t/26e-3.zma" --mass 0.01 "$t/16e-3.zma" --sd 0.013
bad "cannot open 'none.zma'" none.zma
echo pass
