#!/bin/sh
# Installs the Debian packages msspice needs to build and test.
#   --check-or-install   quiet when everything is present (make demo, make check, .ci/run)
#   --check              only says what is missing, and fails (a plain make, make install)
set -e
PKGS="gcc make flex bison libsuitesparse-dev libarpack2-dev liblapack-dev libopenblas0-serial libnlopt-dev libpagmo-dev libgsl-dev libmumps-seq-dev libopenmpi-dev openmpi-bin ngspice gnuplot-nox calculix-ccx man-db groff-base python3 clang libclang-rt-14-dev libomp-dev"
missing=""
have() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }
for p in $PKGS; do have "$p" || missing="$missing $p"; done
# python3 may come from outside Debian; accept any python3 on PATH.
case "$missing" in *python3*) command -v python3 >/dev/null 2>&1 && missing=$(echo "$missing" | sed 's/ python3//');; esac
[ -z "$missing" ] && exit 0
if [ "${1:-}" = "--check" ]; then
    echo "msspice: missing Debian packages:$missing" >&2
    echo "msspice: 'make demo' or 'make check' installs them (as root), or: apt-get install$missing" >&2
    exit 1
fi
if [ "$(id -u)" != 0 ]; then
    echo "msspice: missing Debian packages:$missing" >&2
    echo "msspice: run as root: apt-get install$missing" >&2
    exit 1
fi
echo "msspice: installing$missing" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq >&2
apt-get install -y -qq $missing >&2
