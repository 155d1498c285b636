#!/bin/sh
# msspice elements: the table of SI units and plausible ranges equals the
# one msspice-netlist(5) prints, and the checks use it (a value just inside
# and just outside a range).
set -u
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
$MSSPICE elements > "$t/table" || exit 1
# the two blocks of the manual, the parameters and (after a blank line) the quantities
block() {
    sed -n "/^\\.\\\\\" begin: $1/,/^\\.\\\\\" end/p" man/msspice-netlist.5 |
        sed '1,4d' | sed '$d' | sed '$d' | sed '$d' | sed '$d' |
        sed -e 's/^\\&//' -e 's/\\-/-/g' -e 's/\\\\/\\/g'
}
{ block "the output of msspice elements"; echo; block "the quantities of msspice elements"; } > "$t/man"
cmp "$t/table" "$t/man" || { diff "$t/table" "$t/man"; echo "man page table differs from msspice elements"; exit 1; }
grep -q '^YDRIVER        mms         kg       1e-07 to 1 ' "$t/table" || { echo "no mms row"; exit 1; }
grep -q '^YDRIVER        xmax        m        value  ' "$t/table" || { echo "no quantity row of xmax"; exit 1; }
grep -q '^YPORT          i           m^3/s    point  ' "$t/table" || { echo "no quantity row of a port's flow"; exit 1; }
# the range decides: 0.5 m port radius is plausible, 0.51 m is not
for r in 0.5 0.51; do
    cat > "$t/p.cir" <<EOD
port
V1 1 0 AC 1
R1 1 a 1
YPORT duct a 0 r=$r l=0.1
.ac lin 2 5 10
.print ac vm(a)
.end
EOD
    $MSSPICE run "$t/p.cir" -o /dev/null 2> "$t/err" || { cat "$t/err"; exit 1; }
    case $r in
    0.5) [ ! -s "$t/err" ] || { cat "$t/err"; exit 1; } ;;
    *) grep -q "warning: r=0.51 of port 'duct' reads as 0.51 m, above the plausible 0.0001 to 0.5 m" "$t/err" ||
           { cat "$t/err"; exit 1; } ;;
    esac
done
# bad usage
$MSSPICE elements extra 2> "$t/err"; [ $? -eq 2 ] || exit 1
grep -q "elements takes no arguments" "$t/err" || exit 1
echo ok
