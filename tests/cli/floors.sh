#!/bin/sh
# tests/floors against the runner and the tree: a line for every part that
# tests/run.sh checks (and none for a part it does not), each a positive
# count; the parts counted one check per file (golden, errors, meas, cli)
# hold no more files than their floor allows for, so a file removed without
# its floor lowered fails here at once, not only in a full run.
set -eu
parts=$(sed -n 's/.*floor "$label" \([a-z]*\).*/\1/p' tests/run.sh | sort -u)
lines=$(sed -n 's/^\([a-z][a-z]*\)  *[0-9][0-9]*$/\1/p' tests/floors | sort -u)
[ -n "$parts" ] || { echo "FAIL: no floor calls found in tests/run.sh"; exit 1; }
[ "$parts" = "$lines" ] || { echo "FAIL: tests/run.sh checks [$(echo $parts)], tests/floors has [$(echo $lines)]"; exit 1; }
floor() { sed -n "s/^$1  *\([0-9][0-9]*\)\$/\1/p" tests/floors; }
for p in $parts; do
    [ "$(floor "$p")" -gt 0 ] || { echo "FAIL: tests/floors: $p has no positive count"; exit 1; }
done
# one check per file: the files there now reach the floor
count() { n=0; for f in "$@"; do [ -f "$f" ] && n=$((n + 1)); done; echo $n; }
for p in golden errors meas cli; do
    case $p in
        golden) have=$(count tests/golden/*.cir) ;;
        errors) have=$(count tests/errors/*.cir) ;;
        meas) have=$(count tests/meas/*.cir) ;;
        cli) have=$(count tests/cli/*.sh) ;;
    esac
    want=$(floor $p)
    [ "$have" -ge "$want" ] || { echo "FAIL: $p: $have files, fewer than its floor $want (tests/floors)"; exit 1; }
    echo "$p: $have files, floor $want"
done
echo pass
