# make install PREFIX=... puts the binary and both man pages in place, and
# the installed binary (the build under test: build-san/ in the sanitizer
# pass) runs a deck.
set -e
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
bdir=$(dirname "${MSSPICE:-build/msspice}")
make -s install PREFIX="$t" BUILD="$bdir" -o "$bdir/msspice" > "$t/log" 2>&1 || { cat "$t/log"; exit 1; }
[ -x "$t/bin/msspice" ]
cmp "$t/bin/msspice" "$bdir/msspice" || { echo "installed binary is not $bdir/msspice"; exit 1; }
[ -f "$t/share/man/man1/msspice.1" ]
[ -f "$t/share/man/man5/msspice-netlist.5" ]
"$t/bin/msspice" run netlists/rlc-bandpass.cir | head -1 | grep -q '^freq,vdb(out),vp(out),vm(out)$'
echo pass
