#!/usr/bin/env bash
# Frames per second through the JNI shim on vcan0 against the same loop in C, in one qemu guest
# (Debian's kernel, recipes/socketcan-qemu.md). Each loop writes a frame on one raw socket and
# reads it back on a second, N times (src/test/c/canbench.c and
# src/test/java/macs/ofai/robot/kurt2/guest/SocketCanThroughput.java).
# Needs a build first:  ./mvnw -B -pl kurt2-jni -am verify -DskipTests   (or any verify run)
# Usage: kurt2-jni/ci/guest-bench.sh [N=100000] [CACHE=/var/cache/kurt2-jni-guest]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
n="${1:-100000}"
cache="${2:-/var/cache/kurt2-jni-guest}"
build="$here/target"
for f in "$build/native-test/canbench" "$build/test-classpath.txt" "$build/classes/native/linux-x86_64/libkurt2can.so"; do
  [ -e "$f" ] || { echo "guest-bench: $f is missing: build the module first (./mvnw -pl kurt2-jni -am verify -DskipTests)" >&2; exit 2; }
done
bash "$here/ci/prepare-guest.sh" "$cache"
java="$("$here/../bin/jdk")/bin/java"
jopts="-XX:TieredStopAtLevel=1 --enable-native-access=ALL-UNNAMED"
cp="$build/classes:$build/test-classes:$(cat "$build/test-classpath.txt")"
out="$build/guest-bench"
mkdir -p "$out"
cat > "$out/bench.sh" <<SCRIPT
echo "kernel \$(uname -r), \$(nproc) vCPUs (qemu TCG)"
for i in 1 2 3; do "$build/native-test/canbench" vcan0 $n; done
for i in 1 2 3; do "$java" $jopts -cp "$cp" macs.ofai.robot.kurt2.guest.SocketCanThroughput vcan0 $n; done
SCRIPT
bash "$here/ci/guest-run.sh" "$cache" "$build" "$out" "$out/bench.sh" 300
cat "$out/guest.log"
