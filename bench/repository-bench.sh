#!/usr/bin/env bash
# Runs AffordanceRepositoryBenchmark on both databases: SQLite, and PostgreSQL on a temporary
# server started here (Debian's postgresql binaries; as root the server runs as nobody), which is
# stopped and removed at the end. Build first: ./mvnw -B -pl bench -am package -DskipTests
#   bench/repository-bench.sh [JMH options, default: -f 1 -wi 2 -i 3]
# (-jvmArgsAppend on the command line replaces the benchmark's own @Fork arguments: repeated here.)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
JAVA_HOME="$("$here/bin/jdk")"
jar="$here/bench/target/benchmarks.jar"
[ -f "$jar" ] || { echo "repository-bench.sh: build first: ./mvnw -B -pl bench -am package -DskipTests" >&2; exit 2; }
bin="$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -1)"
[ -x "$bin/pg_ctl" ] || { echo "repository-bench.sh: no PostgreSQL server binaries: apt-get install postgresql" >&2; exit 2; }
as=()
if [ "$(id -u)" = 0 ]; then as=(runuser -u nobody --); fi
dir="$(mktemp -d /tmp/macs-pg-bench-XXXXXX)"
[ "$(id -u)" = 0 ] && chown nobody:nogroup "$dir"
chmod 700 "$dir"
cleanup() { "${as[@]}" "$bin/pg_ctl" -D "$dir/data" -m immediate -w stop >/dev/null 2>&1 || true; rm -rf "$dir"; }
trap cleanup EXIT
export MACS_REPOSITORY_USER=macs
MACS_REPOSITORY_PASSWORD="bench-$RANDOM$RANDOM"
export MACS_REPOSITORY_PASSWORD
printf '%s\n' "$MACS_REPOSITORY_PASSWORD" > "$dir/pw"
[ "$(id -u)" = 0 ] && chown nobody:nogroup "$dir/pw"
"${as[@]}" "$bin/initdb" -D "$dir/data" -U macs --pwfile="$dir/pw" --auth=scram-sha-256 -E UTF8 --no-locale >/dev/null
rm -f "$dir/pw"
port="$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')"
"${as[@]}" "$bin/pg_ctl" -D "$dir/data" -l "$dir/server.log" -w -o "-p $port -k $dir -c listen_addresses=127.0.0.1 -c fsync=on -c synchronous_commit=on" start >/dev/null
opts=("$@")
[ ${#opts[@]} -gt 0 ] || opts=(-f 1 -wi 2 -i 3)
"$JAVA_HOME/bin/java" -jar "$jar" AffordanceRepositoryBenchmark -p db=sqlite,postgresql \
  -jvmArgsAppend "--enable-native-access=ALL-UNNAMED -Dorg.slf4j.simpleLogger.log.macs.ofai=warn -Dmacs.bench.jdbc=jdbc:postgresql://127.0.0.1:$port/postgres" \
  "${opts[@]}"
