# make install PREFIX=... puts the binary and both man pages in place, and
# the installed binary (the build under test: build-san/ in the sanitizer
# pass) runs a deck, and one that opens the numerical libraries' object.
set -e
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
bdir=$(dirname "${MSSPICE:-build/msspice}")
make -s install PREFIX="$t" BUILD="$bdir" -o "$bdir/msspice" > "$t/log" 2>&1 || { cat "$t/log"; exit 1; }
[ -x "$t/bin/msspice" ]
cmp "$t/bin/msspice" "$bdir/msspice" || { echo "installed binary is not $bdir/msspice"; exit 1; }
[ -f "$t/share/man/man1/msspice.1" ]
[ -f "$t/share/man/man5/msspice-netlist.5" ]
"$t/bin/msspice" run netlists/rlc-bandpass.cir | head -1 | grep -q '^freq,vdb(out),vp(out),vm(out)$'
# the numerical libraries' object, which the installed binary opens from PREFIX/lib/msspice: a BEM
[ -f "$t/lib/msspice/msspice-numeric.so" ]
printf '%s\n' '* a box at one frequency' '.model cab enclosure (shape=box w=0.2 h=0.35 d=0.29)' 'V1 in 0 AC 1' \
    'R1 in a 10' 'YRADIATOR woofer a 0 a=80m enclosure=cab' '.ac list 100' '.print ac spl(woofer, r=2)' '.end' > "$t/bem.cir"
"$t/bin/msspice" run "$t/bem.cir" --no-cache -o "$t/bem.csv"
"$bdir/msspice" run "$t/bem.cir" --no-cache -o "$t/bem-build.csv"
cmp "$t/bem.csv" "$t/bem-build.csv"
echo pass
