#!/bin/sh
# Writes the tables of `msspice elements` into msspice-netlist(5): the
# parameters between the lines '.\" begin: the output of msspice elements'
# and the next '.\" end', the quantities after the blank line between
# '.\" begin: the quantities of msspice elements' and its '.\" end'
# (tests/cli/elements.sh checks that they agree).
# Usage: sh scripts/man-elements.sh [MSSPICE] (default build/msspice)
set -eu
MSSPICE=${1:-build/msspice}
man=man/msspice-netlist.5
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
"$MSSPICE" elements > "$t/all"
# troff: a backslash doubled, a minus \-, a leading dot or quote kept by \&
esc() { sed -e 's/\\/\\\\/g' -e 's/-/\\-/g' -e "s/^\([.']\)/\\\\\&\1/"; }
sed '/^$/,$d' "$t/all" | esc > "$t/params"
sed '1,/^$/d' "$t/all" | esc > "$t/quantities"
awk -v P="$t/params" -v Q="$t/quantities" '
    function body(f,   l) { print ".nf"; print ".ft CR"; print ".ps -1"; while ((getline l < f) > 0) print l; print ".ps"; print ".ft"; print ".fi" }
    skip && /^\.\\" end/ { skip = 0 }
    skip { next }
    { print }
    /^\.\\" begin: the output of msspice elements/ { body(P); skip = 1 }
    /^\.\\" begin: the quantities of msspice elements/ { body(Q); skip = 1 }
' "$man" > "$t/man"
cp "$t/man" "$man"
