#!/bin/sh
# Line coverage of the netlist reader (parser/, with the generated scanner
# and grammar) and of elaboration (elab/: subcircuit expansion, .if,
# source lowering) by the whole test suite, measured with gcov on a
# --coverage build in build-cov/. Prints one line per file and the totals.
# Usage: sh scripts/coverage.sh
set -eu
cd "$(dirname "$0")/.."
rm -rf build-cov
make -s BUILD=build-cov CFLAGS="-O0 -g" SAN="--coverage" build-cov/msspice unit-tests > /dev/null
sh tests/run.sh --only build-cov | tail -1
for f in parser/card.c parser/deck.c elab/elab.c elab/dots.c elab/lower.c gen/lexer.c gen/grammar.c; do
    case $f in gen/*) src=build-cov/$f ;; *) src=$f ;; esac
    obj=build-cov/${f%.c}.o
    (cd "$(dirname "$obj")" && gcov -n "$(basename "$obj")" 2>/dev/null) |
        awk -v f="$f" '/^File/ { want = index($0, "/" f "'"'"'") || index($0, "'"'"'" f "'"'"'") } \
             want && /^Lines executed/ { split($2, a, ":"); sub("%", "", a[2]); print f, a[2], $4; want = 0 }'
done | awk '{ n = $3 + 0; hit += $2 * n / 100; tot += n; printf "%-16s %6.2f%% of %d lines\n", $1, $2, n }
            END { printf "%-16s %6.2f%% of %d lines\n", "total", 100 * hit / tot, tot }'
