package macs.ofai.bench.peers;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.IntToDoubleFunction;

import macs.ofai.learning.clustering.ThresholdClusterer;
import macs.ofai.learning.comparison.ComparatorDoubleArea;
import macs.ofai.learning.comparison.ComparatorDoubleCorrelation;
import macs.ofai.learning.comparison.DistanceBatch;
import macs.ofai.learning.data.GenericTrajectory;

/**
 * The project's side of {@code bench/peers/run.sh}: the same work as the C and numpy/scipy peers,
 * on the same data files (raw little-endian float64, rows × samples), printing one {@code RESULT}
 * line per measurement in the peers' format:
 * {@code RESULT <work> <impl> threads=<t> wall_s=<s> cpu_s=<s> units=<u> check=<c>}.
 *
 * <p>Usage: {@code ProjectSide area|area-pairs|corr|linkage <file> <rows> <samples> <threads> [repeats]}.
 * {@code area} and {@code corr}: the distance of every pair i &lt; j (exact, no early exit; the
 * check is the sum of distances), by blocks of rows ({@code DistanceBatch.distances});
 * {@code area-pairs}: the same pairs one {@code DistanceBatch.distance(i, j)} call each, as a
 * caller that needs single pairs makes them (the C peer's {@code areal1} loop does the same); {@code linkage}: single linkage at the Area default threshold
 * (the check is the number of clusters and a hash of the labels). CPU time is that of the
 * threads doing the work, so a loaded machine shows in the wall time, not in the CPU time.
 */
public final class ProjectSide {
    private static final ThreadMXBean CPU = ManagementFactory.getThreadMXBean();

    private ProjectSide() {
    }

    static List<GenericTrajectory<Double>> read(Path file, int rows, int samples) throws IOException {
        ByteBuffer b = ByteBuffer.wrap(Files.readAllBytes(file)).order(ByteOrder.LITTLE_ENDIAN);
        if (b.capacity() != (long) rows * samples * 8) {
            throw new IOException(file + ": " + b.capacity() + " bytes, expected " + rows + " × " + samples + " × 8");
        }
        long[] t = new long[samples];
        for (int k = 0; k < samples; k++) {
            t[k] = 10L * k;
        }
        List<GenericTrajectory<Double>> out = new ArrayList<>(rows);
        for (int i = 0; i < rows; i++) {
            double[] v = new double[samples];
            for (int k = 0; k < samples; k++) {
                v[k] = b.getDouble();
            }
            out.add(GenericTrajectory.ofDoubles("x", t, v));
        }
        return out;
    }

    /** Wall and CPU seconds of a measurement, and its check value. */
    record Timing(double wall, double cpu, String check) { }

    /**
     * The distance of every pair i &lt; j, blocks of four rows dealt out to {@code threads} threads, a
     * block one {@code distances} call (over columns i0+1 … n−1: the few pairs j ≤ i inside a block
     * are computed too and not summed).
     */
    static Timing allPairs(DistanceBatch batch, int threads) throws InterruptedException {
        int n = batch.size();
        // four rows at a time (DistanceBatch.distances: the Area batch reads each column once for the
        // four), each row's distances summed in j order
        int block = 4;
        ThreadLocal<double[]> buffers = ThreadLocal.withInitial(() -> new double[block * n]);
        IntToDoubleFunction rows = i0 -> {
            int i1 = Math.min(n, i0 + block);
            double[] d = buffers.get();
            int w = n - (i0 + 1);
            batch.distances(i0, i1, i0 + 1, n, d, 0);
            double s = 0;
            for (int i = i0; i < i1; i++) {
                for (int j = i + 1; j < n; j++) {
                    s += d[(i - i0) * w + (j - i0 - 1)];
                }
            }
            return s;
        };
        return dealt(n, block, threads, rows);
    }

    /** The distance of every pair i &lt; j, one {@code distance} call each, rows dealt out to {@code threads} threads. */
    static Timing pairByPair(DistanceBatch batch, int threads) throws InterruptedException {
        int n = batch.size();
        return dealt(n, 1, threads, i -> {
            double r = 0;
            for (int j = i + 1; j < n; j++) {
                r += batch.distance(i, j);
            }
            return r;
        });
    }

    /**
     * {@code item} applied to 0, step, 2·step, … below {@code n}, the items dealt out to
     * {@code threads} threads as they become free; the check is the sum of what the items return.
     * CPU time is that of the threads doing the work.
     */
    private static Timing dealt(int n, int step, int threads, IntToDoubleFunction item) throws InterruptedException {
        AtomicInteger next = new AtomicInteger();
        double[] sums = new double[threads];
        long[] cpu = new long[threads];
        Thread[] ts = new Thread[threads];
        long t0 = System.nanoTime();
        for (int w = 0; w < threads; w++) {
            int me = w;
            ts[w] = new Thread(() -> {
                long c0 = CPU.getCurrentThreadCpuTime();
                double s = 0;
                for (int i = next.getAndAdd(step); i < n; i = next.getAndAdd(step)) {
                    s += item.applyAsDouble(i);
                }
                sums[me] = s;
                cpu[me] = CPU.getCurrentThreadCpuTime() - c0;
            });
            ts[w].start();
        }
        for (Thread t : ts) {
            t.join();
        }
        double wall = (System.nanoTime() - t0) / 1e9;
        double total = 0;
        long cpuTotal = 0;
        for (int w = 0; w < threads; w++) {
            total += sums[w];
            cpuTotal += cpu[w];
        }
        return new Timing(wall, cpuTotal / 1e9, String.format(Locale.ROOT, "%.9e", total));
    }

    static Timing linkage(DistanceBatch batch, double threshold, int threads) {
        long c0 = processCpu();
        long t0 = System.nanoTime();
        int[] labels = ThresholdClusterer.singleLinkage(batch, threshold, threads);
        double wall = (System.nanoTime() - t0) / 1e9;
        double cpu = (processCpu() - c0) / 1e9;
        int clusters = 0;
        long hash = 1;
        for (int l : labels) {
            clusters = Math.max(clusters, l + 1);
            hash = hash * 1_000_003L + l;
        }
        return new Timing(wall, cpu, clusters + ":" + Long.toHexString(hash));
    }

    private static long processCpu() {
        return ((com.sun.management.OperatingSystemMXBean) ManagementFactory.getOperatingSystemMXBean()).getProcessCpuTime();
    }

    public static void main(String[] args) throws Exception {
        if (args.length < 5) {
            System.err.println("usage: ProjectSide area|area-pairs|corr|linkage <file> <rows> <samples> <threads> [repeats]");
            System.exit(2);
        }
        String work = args[0];
        int rows = Integer.parseInt(args[2]);
        int samples = Integer.parseInt(args[3]);
        int threads = Integer.parseInt(args[4]);
        int repeats = args.length > 5 ? Integer.parseInt(args[5]) : 3;
        List<GenericTrajectory<Double>> ts = read(Path.of(args[1]), rows, samples);
        DistanceBatch batch = switch (work) {
            case "area", "area-pairs", "linkage" -> new ComparatorDoubleArea().prepare(ts);
            case "corr" -> new ComparatorDoubleCorrelation().prepare(ts);
            default -> throw new IllegalArgumentException("unknown work " + work);
        };
        long pairs = (long) rows * (rows - 1) / 2;
        double units = switch (work) {
            case "area", "area-pairs" -> (double) pairs * samples;   // element-pairs
            case "corr" -> pairs;                      // pairs
            default -> rows;                           // trajectories clustered
        };
        // the first run warms the JIT up and is not reported
        for (int r = 0; r <= repeats; r++) {
            Timing t = switch (work) {
                case "linkage" -> linkage(batch, ComparatorDoubleArea.DEFAULT_THRESHOLD, threads);
                case "area-pairs" -> pairByPair(batch, threads);
                default -> allPairs(batch, threads);
            };
            if (r > 0) {
                // pair by pair is the same work as area's, by another implementation
                System.out.printf(Locale.ROOT, "RESULT %s %s threads=%d wall_s=%.4f cpu_s=%.4f units=%.6e check=%s%n",
                        work.equals("area-pairs") ? "area" : work, work.equals("area-pairs") ? "java-pairs" : "java",
                        threads, t.wall(), t.cpu(), units, t.check());
            }
        }
    }
}
