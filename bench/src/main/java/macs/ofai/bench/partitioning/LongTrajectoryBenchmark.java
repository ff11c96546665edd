package macs.ofai.bench.partitioning;

import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;

import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.partitioning.GraphPartitioner;

/**
 * Issue 10's long trajectory: a space of three TrajectorySets whose Double channel has
 * {@code samples} samples in two of them and 1,000 in the third (resampled to the long length when
 * compared), partitioned whole (area and correlation, lags up to 10 %: the correlation takes the
 * FFT path). Single shot per iteration. The default is the most a trajectory may hold,
 * {@link GenericTrajectory#MAX_SAMPLES} (2^20 = 1,048,576: DESIGN 3, Limits); 10 million samples,
 * the case, are refused with that limit when the trajectory is built or read.
 *
 * <pre>
 * java -jar bench/target/benchmarks.jar LongTrajectoryBenchmark
 * java -jar bench/target/benchmarks.jar LongTrajectoryBenchmark -p samples=100000,1048576
 * java -Xmx12g --add-modules jdk.incubator.vector -cp bench/target/benchmarks.jar \
 *     macs.ofai.bench.partitioning.LongTrajectoryBenchmark [samples] [runs]   # wall and CPU seconds
 * </pre>
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.SingleShotTime)
@OutputTimeUnit(TimeUnit.SECONDS)
@Fork(value = 1, jvmArgsAppend = {"-Xmx12g", "--add-modules", "jdk.incubator.vector"})
@Warmup(iterations = 1)
@Measurement(iterations = 3)
public class LongTrajectoryBenchmark {

    @Param({"1048576"})
    public int samples;

    private ApplicationSpace space;

    static GenericTrajectory<Double> channel(int n, long seed, int shift) {
        SplittableRandom r = new SplittableRandom(seed);
        long[] t = new long[n];
        double[] v = new double[n];
        for (int k = 0; k < n; k++) {
            t[k] = 10L * k;
            v[k] = 2 + Math.sin((k + shift) * 2e-5 * 1_000_000.0 / n * 10) + 0.1 * r.nextGaussian();
        }
        return GenericTrajectory.ofDoubles("long channel", t, v);
    }

    @Setup
    public void setUp() {
        space = new ApplicationSpace("long");
        int[] lengths = {samples, samples, 1000};
        for (int i = 0; i < lengths.length; i++) {
            TrajectorySet s = new TrajectorySet("ts" + i);
            s.add(channel(lengths[i], i, i * 7));
            space.addTrajectorySet(s);
        }
    }

    /** Partitions the space {@code runs} times (default 3) and prints wall and process CPU seconds of each. */
    public static void main(String[] args) {
        LongTrajectoryBenchmark b = new LongTrajectoryBenchmark();
        b.samples = args.length > 0 ? Integer.parseInt(args[0]) : GenericTrajectory.MAX_SAMPLES;
        int runs = args.length > 1 ? Integer.parseInt(args[1]) : 3;
        b.setUp();
        var os = (com.sun.management.OperatingSystemMXBean) java.lang.management.ManagementFactory.getOperatingSystemMXBean();
        for (int r = 0; r < runs; r++) {
            long c0 = os.getProcessCpuTime();
            long t0 = System.nanoTime();
            int clusters = b.partition();
            System.out.printf(java.util.Locale.ROOT, "partitioned 3 sets of %d, %d and 1000 samples: %.2f s wall, %.2f s CPU, %d clusters%n",
                    b.samples, b.samples, (System.nanoTime() - t0) / 1e9, (os.getProcessCpuTime() - c0) / 1e9, clusters);
        }
    }

    @Benchmark
    public int partition() {
        GraphPartitioner p = new GraphPartitioner(Part.COMPLETE);
        p.partition(space);
        return p.getClusterers().stream().mapToInt(c -> c.getNumberOfClusters()).sum();
    }
}
