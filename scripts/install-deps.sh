#!/bin/sh
# Installs the Debian packages msspice needs, by what they are needed for.
# Usage: sh scripts/install-deps.sh --check|--check-or-install [SET...]
#   --check-or-install   quiet when everything is present (make demo, make check, .ci/run)
#   --check              only says what is missing, and fails (a plain make, make install)
# SETs (none named: all of them, what make check and .ci/run need):
#   build   compiling and linking msspice and its library (a plain make, make install)
#   mpi     the Open MPI build (make MPI=1)
#   run     the plot command's gnuplot and the man pages' reader (make demo)
#   test    the reference peers the tests compare against (ngspice, CalculiX),
#           the fuzzers' compiler (clang), Debian's python3 with numpy, and
#           the mpi and run sets (make check builds and runs the MPI build)
set -e
BUILD="gcc g++ make flex bison libsuitesparse-dev libarpack2-dev liblapack-dev libopenblas0-serial libnlopt-dev libpagmo-dev libgsl-dev libmumps-seq-dev libxxhash-dev"
MPI="libopenmpi-dev openmpi-bin"
RUN="gnuplot-nox man-db groff-base"
TEST="ngspice calculix-ccx python3 python3-numpy clang libclang-rt-14-dev libomp-dev"
mode=${1:-}
case "$mode" in
--check|--check-or-install) shift ;;
"") mode=--check-or-install ;;   # no arguments: everything, installed
*) echo "usage: sh scripts/install-deps.sh --check|--check-or-install [build|mpi|run|test]..." >&2; exit 2 ;;
esac
[ $# -gt 0 ] || set -- build test
PKGS=""
for s in "$@"; do
    case "$s" in
    build) PKGS="$PKGS $BUILD" ;;
    mpi) PKGS="$PKGS $MPI" ;;
    run) PKGS="$PKGS $RUN" ;;
    test) PKGS="$PKGS $MPI $RUN $TEST" ;;
    *) echo "install-deps.sh: unknown set '$s' (build, mpi, run, test)" >&2; exit 2 ;;
    esac
done
missing=""
have() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }
for p in $PKGS; do
    case " $missing " in *" $p "*) continue ;; esac
    have "$p" || missing="$missing $p"
done
# python3 may come from outside Debian; accept any python3 on PATH.
case "$missing" in *" python3 "*|*" python3") command -v python3 >/dev/null 2>&1 && missing=$(echo "$missing" | sed 's/ python3\( \|$\)/\1/');; esac
[ -z "$missing" ] && exit 0
if [ "$mode" = "--check" ]; then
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
