#!/bin/sh
# Writes the output of `msspice elements` (the parameter tables: every
# Y-device's parameters, the .model keys, the listening and .meas arguments,
# .options) into msspice-netlist(5), between its begin and end markers, in
# roff: a line's leading '.' and every '-' and '\' escaped.
# Usage: sh scripts/man-elements.sh [MSSPICE] (default build/msspice).
set -eu
MSSPICE=${1:-build/msspice}
page=man/msspice-netlist.5
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
"$MSSPICE" elements | sed -e 's/\\/\\\\/g' -e 's/-/\\-/g' -e 's/^\./\\\&./' > "$t/table"
awk -v table="$t/table" '
    /^\.\\" begin: the output of msspice elements/ { print; getline; print; getline; print; getline; print
        while ((getline line < table) > 0) print line; skip = 1; next }
    skip && /^\.ps$/ { skip = 0 }
    !skip { print }' "$page" > "$t/page"
cp "$t/page" "$page"
