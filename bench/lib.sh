# What the benchmark scripts share; sourced after $top (the repository) is
# set, as: . "$top/bench/lib.sh"

# die MESSAGE: the script's name, the message, exit 2
die() { echo "${0#"$top"/}: $*" >&2; exit 2; }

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

# med LABEL COLUMN: the median over the rounds' timing files $tmp/t.LABEL.*
# of a column of /usr/bin/time -f '%e %M' (1 wall s, 2 peak RSS kB)
med() {
    cat "$tmp"/t."$1".* | awk -v c="$2" '{print $c}' | sort -g |
        awk '{v[NR] = $1} END {print NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'
}

# ms_copy PROGRAM DIR: a private copy of the program as DIR/msspice, with the
# shared objects it opens from beside itself (msspice-numeric.so,
# msspice-pagmo.so), so that a rebuild meanwhile does not change what is timed
ms_copy() {
    mkdir -p "$2" && cp "$1" "$2/msspice" || return 1
    for so in "$(dirname "$1")"/msspice-*.so; do
        [ ! -f "$so" ] || cp "$so" "$2/" || return 1
    done
}
