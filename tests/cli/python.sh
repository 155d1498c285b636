#!/bin/sh
# The Python module as installed by make install PREFIX=... (under
# lib/python3/dist-packages, loading the library of the same prefix with no
# LD_LIBRARY_PATH), run by Debian's /usr/bin/python3 with numpy:
# python/test_msspice.py. The sanitized pass skips it: Debian's interpreter
# is not built with AddressSanitizer (the library's own checks there are
# library.sh's).
set -eu
MSSPICE=${MSSPICE:-build/msspice}
bdir=$(dirname "$MSSPICE")
if ldd "$MSSPICE" 2>/dev/null | grep -q libasan; then echo "pass (normal build only)"; exit 0; fi
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
export MSSPICE_CACHE="$t/cache"
make -s install PREFIX="$t/p" BUILD="$bdir" -o "$bdir/msspice" > "$t/log" 2>&1 || { cat "$t/log"; exit 1; }
unset LD_LIBRARY_PATH MSSPICE_LIBRARY
PYTHONPATH="$t/p/lib/python3/dist-packages" /usr/bin/python3 "$(dirname "$0")/python/test_msspice.py" "$MSSPICE" "$t"
