#!/bin/sh
# A mistyped command-line option: the error names the option nearest to it
# among the command's own (its parameter table), exit status 2. Every long
# option of each command's usage is found from a misspelling of it (so the
# table holds every option the usage lists); a one-letter option gets no
# guess (every letter is one edit from -o).
set -u
MSSPICE=${MSSPICE:-build/msspice}
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
fail=0 n=0
for cmd in run merge diff ts spin align fit driver modes plot; do
    $MSSPICE "$cmd" --help > "$t/usage" || { echo "$cmd --help failed"; exit 1; }
    for opt in $(grep -o -- '--[a-z][a-z-]*' "$t/usage" | sort -u); do
        case $cmd in driver) pre="import x.txt" ;; *) pre="" ;; esac
        typo=$(echo "$opt" | sed 's/\(.\)\(.\)$/\2\1/')   # its last two letters swapped: --rtlo
        [ "$typo" != "$opt" ] || typo=$(echo "$opt" | sed 's/.$//')   # --mass: --mas
        # shellcheck disable=SC2086
        $MSSPICE "$cmd" $pre "$typo" > /dev/null 2> "$t/err"
        rc=$?
        if [ $rc -ne 2 ] || ! grep -q -- "msspice: error: unknown option '$typo': did you mean '$opt'?" "$t/err"; then
            echo "$cmd $typo: exit $rc"; cat "$t/err"; fail=1
        fi
        n=$((n + 1))
    done
done
$MSSPICE run -x a.cir > /dev/null 2> "$t/err"; [ $? -eq 2 ] || { echo "-x: not exit 2"; fail=1; }
grep -q "^msspice: error: unknown option '-x'$" "$t/err" || { echo "-x: a guess"; cat "$t/err"; fail=1; }
$MSSPICE run --frobnicate a.cir > /dev/null 2> "$t/err"
grep -q "^msspice: error: unknown option '--frobnicate'$" "$t/err" || { echo "--frobnicate: a guess"; cat "$t/err"; fail=1; }
[ $n -ge 45 ] || { echo "only $n options found in the usage texts"; fail=1; }
[ $fail -eq 0 ] && echo ok
exit $fail
