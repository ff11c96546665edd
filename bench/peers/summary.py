"""Medians and project/peer ratios of the RESULT lines that bench/peers/run.sh collected.

  python summary.py results.txt

Rates are units per second (area: element-pairs, corr: pairs, linkage: trajectories), from the
median of the wall times and of the CPU times of each (work, implementation, threads). A ratio
above 1 means the project is faster. One-thread runs are compared by CPU time (what the machine's
load does not inflate) and by wall time; runs on several threads by wall time only.
"""
import collections
import statistics
import sys


def main():
    runs = collections.defaultdict(list)
    loads = []
    for line in open(sys.argv[1]):
        parts = line.split()
        if not parts:
            continue
        if parts[0] == "LOAD":
            loads.append(" ".join(parts[1:]))
            continue
        if parts[0] != "RESULT":
            continue
        work, impl = parts[1], parts[2]
        kv = dict(p.split("=", 1) for p in parts[3:])
        runs[(work, impl, int(kv["threads"]))].append(
            (float(kv["wall_s"]), float(kv["cpu_s"]), float(kv["units"]), kv["check"]))
    print("load average (1, 5, 15 min) at each round: " + "; ".join(loads))
    print()
    print("%-8s %-18s %7s %5s %12s %12s %12s  %s" % ("work", "implementation", "threads", "runs", "wall s (med)",
                                                     "rate (wall)", "rate (cpu)", "check"))
    med = {}
    for key in sorted(runs):
        rs = runs[key]
        wall = statistics.median(r[0] for r in rs)
        cpu = statistics.median(r[1] for r in rs)
        units = rs[0][2]
        med[key] = (units / wall, units / cpu if cpu > 0 else float("nan"), rs[0][3])
        print("%-8s %-18s %7d %5d %12.3f %12.4g %12.4g  %s" % (key + (len(rs), wall, units / wall, units / cpu, rs[0][3])))
    print()

    def ratio(work, project_threads, peer, peer_threads, cpu, project="java"):
        a = med.get((work, project, project_threads))
        b = med.get((work, peer, peer_threads))
        if not a or not b:
            return
        how = "cpu" if cpu else "wall"
        r = a[1] / b[1] if cpu else a[0] / b[0]
        agree = ""
        try:
            ca, cb = float(a[2]), float(b[2])
            agree = "checks agree to %.1e" % (abs(ca - cb) / max(abs(cb), 1e-300))
        except ValueError:
            agree = "labels %s" % ("identical" if a[2] == b[2] else "DIFFER: %s vs %s" % (a[2], b[2]))
        print("%-8s %-10s x%d / %-16s x%d by %-4s: %6.2f   (%s)" % (work, project, project_threads, peer, peer_threads,
                                                                 how, r, agree))

    cores = max([k[2] for k in runs] + [1])
    for cpu in (True, False):
        ratio("area", 1, "scipy-pdist", 1, cpu)
        ratio("area", 1, "c-area", 1, cpu)
        ratio("area", 1, "c-area8", 1, cpu)
        ratio("area", 1, "c-areal1", 1, cpu)
        ratio("area", 1, "c-areal1x4", 1, cpu)
        ratio("area", 1, "c-areal1", 1, cpu, project="java-pairs")
        ratio("corr", 1, "numpy-fft", 1, cpu)
        ratio("corr", 1, "numpy-gemm", 1, cpu)
        ratio("corr", 1, "c-corr", 1, cpu)
    ratio("area", cores, "c-area8-omp", cores, False)
    ratio("area", cores, "c-areal1-omp", cores, False)
    ratio("area", cores, "c-areal1x4-omp", cores, False)
    ratio("corr", cores, "c-corr-omp", cores, False)
    ratio("corr", cores, "numpy-gemm", cores, False)
    ratio("linkage", cores, "scipy-linkage", 1, False)
    ratio("linkage", 1, "scipy-linkage", 1, False)


if __name__ == "__main__":
    main()
