# What the benchmark scripts share; sourced after $top (the repository) is
# set, as: . "$top/bench/lib.sh"

# die MESSAGE: the script's name, the message, exit 2
die() { echo "${0#"$top"/}: $*" >&2; exit 2; }

# need COMMAND PACKAGE: COMMAND on the PATH, else die naming the Debian package
need() { command -v "$1" > /dev/null 2>&1 || die "$1 not found (apt-get install $2)"; }

# scratch: $tmp is KEEP=DIR (kept) or a fresh directory removed at exit
scratch() {
    if [ -n "${KEEP:-}" ]; then
        mkdir -p "$KEEP" || exit 2
        tmp=$(cd "$KEEP" && pwd)
    else
        tmp=$(mktemp -d)
        trap 'rm -rf "$tmp"' EXIT
        trap 'exit 130' INT TERM
    fi
}

# start [NAME]: what every timing benchmark checks first (RUNS a positive
# integer, $MSSPICE built, /usr/bin/time present, as $TIME), then scratch,
# then a private copy of $MSSPICE as $tmp/NAME (default msspice), so that a
# rebuild while the benchmark runs does not change what is timed;
# msspice_src keeps the path it came from and MSSPICE names the copy
start() {
    TIME=/usr/bin/time
    case ${RUNS:-} in ''|*[!0-9]*|0) die "RUNS must be a positive integer (got '${RUNS:-}')" ;; esac
    [ -x "$MSSPICE" ] || die "no msspice at $MSSPICE: run make first"
    [ -x "$TIME" ] || die "$TIME not found (apt-get install time)"
    scratch
    ms_copy "$MSSPICE" "$tmp" "${1:-msspice}" || exit 2
    msspice_src=$MSSPICE
    MSSPICE=$tmp/${1:-msspice}
}

# rotated R WORD...: the words, the first (R - 1) mod N moved to the end:
# round R's order of the configurations, each leading in turn, so that a
# drift of the machine's load falls on all of them alike
rotated() {
    k=$(( ($1 - 1) % ($# - 1) )); shift
    i=0; for w; do [ $i -lt $k ] || printf '%s\n' "$w"; i=$((i + 1)); done
    i=0; for w; do [ $i -ge $k ] || printf '%s\n' "$w"; i=$((i + 1)); done
}

# med LABEL COLUMN: the median over the rounds' timing files $tmp/t.LABEL.*
# of a column of /usr/bin/time -f '%e %M' (1 wall s, 2 peak RSS kB)
med() {
    cat "$tmp"/t."$1".* | awk -v c="$2" '{print $c}' | sort -g |
        awk '{v[NR] = $1} END {print NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'
}

# ms_copy PROGRAM DIR [NAME]: a private copy of the program as DIR/NAME
# (default msspice), with the shared objects it opens from beside itself
# (msspice-numeric.so, msspice-pagmo.so), so that a rebuild meanwhile does
# not change what is timed
ms_copy() {
    mkdir -p "$2" && cp "$1" "$2/${3:-msspice}" || return 1
    for so in "$(dirname "$1")"/msspice-*.so; do
        [ ! -f "$so" ] || cp "$so" "$2/" || return 1
    done
}
