#!/usr/bin/env bash
# Puts the project beside the peers a user would pick, on the same data, in one run:
#   bench/peers/run.sh [rounds] [work ...]      work: area corr linkage (default: all three)
# Builds the plain C loops (gcc -O3 -march=native, without and with -fopenmp), makes a Python venv
# with numpy and scipy, writes the data files (bench/peers/gen.py), builds bench/target/benchmarks.jar
# where missing, then runs project and peers alternately for <rounds> rounds (default 3; the order
# flips every round) and prints the medians and the project/peer ratios (bench/peers/summary.py).
# Everything goes to bench/target/peers (or $MACS_PEERS_DIR); results.txt keeps every RESULT line.
# Per thread: 1-thread runs are compared by CPU time and by wall time; 2-thread runs by wall time.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
here="$root/bench/peers"
out="${MACS_PEERS_DIR:-$root/bench/target/peers}"
rounds="${1:-3}"
shift || true
works=("$@")
[ ${#works[@]} -gt 0 ] || works=(area corr linkage)
mkdir -p "$out/data"
cores="$(nproc)"

echo "== building the C peers (gcc -O3 -march=native)" >&2
gcc -O3 -march=native -o "$out/kernels" "$here/kernels.c" -lm
gcc -O3 -march=native -fopenmp -o "$out/kernels-omp" "$here/kernels.c" -lm

if [ ! -x "$out/venv/bin/python" ] || ! "$out/venv/bin/python" -c 'import numpy, scipy' 2>/dev/null; then
  echo "== making the Python venv (numpy, scipy)" >&2
  python3 -m venv "$out/venv"
  "$out/venv/bin/pip" install -q numpy scipy
fi
py="$out/venv/bin/python"
"$py" "$here/gen.py" "$out/data"

JAVA_HOME="$("$root/bin/jdk")"
jar="$root/bench/target/benchmarks.jar"
if [ ! -f "$jar" ] || [ -n "$(find "$root/learning-core/src/main" "$root/bench/src/main" -newer "$jar" -type f -print -quit)" ]; then
  echo "== building $jar" >&2
  (cd "$root" && JAVA_HOME="$JAVA_HOME" ./mvnw -B -q -ntp -pl bench -am package -DskipTests) >&2
fi
java=("$JAVA_HOME/bin/java" --add-modules jdk.incubator.vector -Xmx8g -cp "$jar" macs.ofai.bench.peers.ProjectSide)

results="$out/results.txt"
: > "$results"
run() { # records the RESULT lines of one command
  echo "   $*" >&2
  "$@" 2> >(grep -v 'WARNING: Using incubator modules' >&2) | tee -a "$results" | sed 's/^/   /' >&2
}
d="$out/data"
project_area() {
  run "${java[@]}" area "$d/area_2000x256.f64" 2000 256 1 3
  run "${java[@]}" area-pairs "$d/area_2000x256.f64" 2000 256 1 3
  run "${java[@]}" area "$d/area_2000x256.f64" 2000 256 "$cores" 3
}
peers_area() {
  run "$out/kernels" area "$d/area_2000x256.f64" 2000 256 3
  run "$out/kernels" area8 "$d/area_2000x256.f64" 2000 256 3
  run "$out/kernels" areal1 "$d/area_2000x256.f64" 2000 256 3
  run "$out/kernels" areal1x4 "$d/area_2000x256.f64" 2000 256 3
  run env OMP_NUM_THREADS="$cores" "$out/kernels-omp" area8 "$d/area_2000x256.f64" 2000 256 3
  run env OMP_NUM_THREADS="$cores" "$out/kernels-omp" areal1 "$d/area_2000x256.f64" 2000 256 3
  run env OMP_NUM_THREADS="$cores" "$out/kernels-omp" areal1x4 "$d/area_2000x256.f64" 2000 256 3
  run "$py" "$here/peers.py" area "$d/area_2000x256.f64" 2000 256 3
}
project_corr() {
  run "${java[@]}" corr "$d/corr_1000x256.f64" 1000 256 1 3
  run "${java[@]}" corr "$d/corr_1000x256.f64" 1000 256 "$cores" 3
}
peers_corr() {
  run "$out/kernels" corr "$d/corr_1000x256.f64" 1000 256 3
  run env OMP_NUM_THREADS="$cores" "$out/kernels-omp" corr "$d/corr_1000x256.f64" 1000 256 3
  run "$py" "$here/peers.py" corr-fft "$d/corr_1000x256.f64" 1000 256 3
  run env OPENBLAS_NUM_THREADS=1 "$py" "$here/peers.py" corr-gemm "$d/corr_1000x256.f64" 1000 256 3
  run env OPENBLAS_NUM_THREADS="$cores" "$py" "$here/peers.py" corr-gemm "$d/corr_1000x256.f64" 1000 256 3
}
project_linkage() {
  run "${java[@]}" linkage "$d/noise_20000x256.f64" 20000 256 "$cores" 1
  run "${java[@]}" linkage "$d/noise_20000x256.f64" 20000 256 1 1
}
peers_linkage() {
  run "$py" "$here/peers.py" linkage "$d/noise_20000x256.f64" 20000 256 1
}
for ((r = 1; r <= rounds; r++)); do
  echo "== round $r of $rounds; load: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
  echo "LOAD round=$r $(cut -d' ' -f1-3 /proc/loadavg)" >> "$results"
  for w in "${works[@]}"; do
    case "$w" in
      area|corr|linkage) ;;
      *) echo "unknown work $w (area, corr, linkage)" >&2; exit 2 ;;
    esac
    # who goes first alternates from round to round
    if (( r % 2 )); then "project_$w"; "peers_$w"; else "peers_$w"; "project_$w"; fi
  done
done
echo "LOAD end $(cut -d' ' -f1-3 /proc/loadavg)" >> "$results"
"$py" "$here/summary.py" "$results"
