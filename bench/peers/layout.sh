#!/usr/bin/env bash
# The floor under durable adds (ApplicationSpacesModuleRmiBenchmark with durable=true): the same
# layout written by plain C (bench/peers/layout.c) with nothing else done — no RMI, no XML, no
# journal, no force — by as many writer processes as there are cores, into one space folder.
#   bench/peers/layout.sh [sets per writer] [writers] [folder]
# Defaults: 5000 sets per writer, one writer per core, 4 trajectories of 4,717 bytes a set (what
# the benchmark's 64-sample Double channels take), in a new folder under ${TMPDIR:-/tmp} (where
# the benchmark's temporary module lies), removed afterwards. Prints a RESULT line: sets per
# second and user and system CPU microseconds per set.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
out="${MACS_PEERS_DIR:-$root/bench/target/peers}"
sets="${1:-5000}"
writers="${2:-$(nproc)}"
parent="${3:-${TMPDIR:-/tmp}}"
mkdir -p "$out"
gcc -O2 -o "$out/layout" "$root/bench/peers/layout.c"
work="$(mktemp -d "$parent/macs-layout.XXXXXX")"
trap 'rm -rf -- "$work"' EXIT
"$out/layout" "$work/space" "$sets" "$writers" 4 4717
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
