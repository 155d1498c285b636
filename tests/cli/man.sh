# The manual pages render without a warning, and msspice-netlist(5) covers
# every element type (the .prefix strings in elements/*.c) and every output
# quantity (the table in core/quantity.c).
set -e
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
pages="man/msspice.1 man/msspice-netlist.5 man/msspice.3"
net=man/msspice-netlist.5
export LC_ALL=C.UTF-8 MANWIDTH=80

render() {   # $1 = page; fails on a non-zero exit or anything on stderr
    st=0
    if command -v man > /dev/null 2>&1; then
        man --warnings -l -E UTF-8 "$1" > "$t/out" 2> "$t/err" || st=$?
        how="man --warnings -l -E UTF-8"
    elif command -v groff > /dev/null 2>&1; then
        groff -man -ww -z "$1" > "$t/out" 2> "$t/err" || st=$?
        how="groff -man -ww -z"
    else
        echo "FAIL: neither man nor groff is installed (Debian: man-db, groff-base)"
        exit 1
    fi
    if [ $st -ne 0 ] || [ -s "$t/err" ]; then
        echo "FAIL: $how $1: exit $st"
        cat "$t/err"
        exit 1
    fi
    [ -s "$t/out" ] || [ "$how" = "groff -man -ww -z" ] || { echo "FAIL: $how $1: no output"; exit 1; }
}

for p in $pages; do
    [ -f "$p" ] || { echo "FAIL: $p is missing"; exit 1; }
    render "$p"
done

# The page's text without font changes, for the checks below.
sed 's/\\f[BIRP]//g; s/\\f(..//g; s/\\-/-/g' "$net" > "$t/net"

# Every element type: named as a word, and with its own subsection.
prefixes=$(sed -n 's/.*\.prefix = "\([^"]*\)".*/\1/p' elements/*.c)
[ -n "$prefixes" ] || { echo "FAIL: no .prefix found in elements/*.c"; exit 1; }
n=0
for p in $prefixes; do
    n=$((n + 1))
    grep -Eq "(^|[^A-Za-z])$p([^A-Za-z]|\$)" "$t/net" || { echo "FAIL: element prefix $p not in $net"; exit 1; }
    grep -Eq "^\\.SS \"?$p " "$net" || { echo "FAIL: no .SS subsection for element $p in $net"; exit 1; }
done

# Every output quantity, written as name( with no letter before it.
quantities=$(grep -o '{"[a-z0-9_]*", MS_PART_' core/quantity.c | sed 's/{"\([^"]*\)".*/\1/')
[ -n "$quantities" ] || { echo "FAIL: no quantity table found in core/quantity.c"; exit 1; }
m=0
for q in $quantities; do
    m=$((m + 1))
    grep -Eq "(^|[^A-Za-z0-9_])$q\\(" "$t/net" || { echo "FAIL: quantity $q( not in $net"; exit 1; }
done

echo "pages render cleanly; $n element types and $m quantities documented"
echo pass
