#!/usr/bin/env bash
# Builds the C parts of kurt2-jni with Debian's gcc (called by the Maven build):
#   build.sh shim  OUT_DIR JNI_INCLUDE JAVA_HOME   -> OUT_DIR/libkurt2can.so (socketcan.c + socketcan_jni.c)
#   build.sh bench OUT_DIR                         -> OUT_DIR/canbench (src/test/c/canbench.c)
# Without gcc or the C headers (Debian packages gcc, libc6-dev) nothing is built: a warning says so
# and the tests that need the shim skip, naming the packages; under CI=true it is an error.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
mode="$1"; out="$2"
if ! command -v gcc > /dev/null 2>&1 || ! echo '#include <linux/can.h>' | gcc -E -x c - > /dev/null 2>&1; then
  msg="gcc or the C headers are missing (Debian packages gcc, libc6-dev): the $mode is not built, and the tests that need it are skipped"
  if [ "${CI:-}" = true ]; then
    echo "kurt2-jni: error: $msg" >&2
    exit 1
  fi
  echo "[WARNING] kurt2-jni: $msg" >&2
  exit 0
fi
mkdir -p "$out"
case "$mode" in
  shim)
    jni="$3"; jdk="$4"
    gcc -std=gnu11 -O2 -fPIC -shared -Wall -Wextra -Werror -I"$here" -I"$jni" -I"$jdk/include" -I"$jdk/include/linux" \
      -o "$out/libkurt2can.so" "$here/socketcan.c" "$here/socketcan_jni.c" -Wl,-z,noexecstack
    ;;
  bench)
    gcc -std=gnu11 -O2 -Wall -Wextra -Werror -o "$out/canbench" "$here/../../test/c/canbench.c"
    ;;
  *)
    echo "build.sh: unknown mode '$mode' (shim, bench)" >&2
    exit 2
    ;;
esac
