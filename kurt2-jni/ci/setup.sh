#!/usr/bin/env bash
# Run as root by .ci/run before the tests: prepares the qemu guest kernel for the SocketCAN tests
# into the stable cache the tests use (see prepare-guest.sh). Idempotent and fast when cached.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
bash "$here/prepare-guest.sh" /var/cache/kurt2-jni-guest
