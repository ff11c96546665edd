package macs.ofai.bench.partitioning;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;

import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

import macs.ofai.learning.comparison.ComparatorDoubleArea;
import macs.ofai.learning.comparison.ComparatorDoubleCorrelation;
import macs.ofai.learning.comparison.DistanceBatch;
import macs.ofai.learning.data.GenericTrajectory;

/**
 * The comparators' all-pairs speed (DESIGN 12): area over all pairs of 2,000 × 256 (exact
 * distances, no early exit: element-pairs/s = 2,000·1,999/2·256 / time), correlation over all
 * pairs of 1,000 × 256 (pairs/s = 499,500 / time). One thread; multiply by the cores a
 * TrajectoryClusterer runs Clusterers on. The fork runs the vector kernels; add
 * {@code -jvmArgsAppend -Dmacs.kernels=scalar} for the scalar ones. The peers (C, numpy, scipy) on
 * the same data: {@code bench/peers/run.sh}.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Fork(value = 1, jvmArgsAppend = {"--add-modules", "jdk.incubator.vector"})
@Warmup(iterations = 2, time = 2)
@Measurement(iterations = 3, time = 3)
public class ComparatorBenchmark {
    private DistanceBatch area;
    private DistanceBatch correlation;

    static List<GenericTrajectory<Double>> series(int count, int n) {
        SplittableRandom r = new SplittableRandom(5);
        List<GenericTrajectory<Double>> out = new ArrayList<>();
        long[] t = new long[n];
        for (int k = 0; k < n; k++) {
            t[k] = 10L * k;
        }
        for (int i = 0; i < count; i++) {
            double[] v = new double[n];
            double f = 1 + r.nextInt(4);
            for (int k = 0; k < n; k++) {
                v[k] = 2 + Math.sin(f * k * 0.05) + 0.1 * r.nextGaussian();
            }
            out.add(GenericTrajectory.ofDoubles("x", t, v));
        }
        return out;
    }

    @Setup
    public void setUp() {
        area = new ComparatorDoubleArea().prepare(series(2000, 256));
        correlation = new ComparatorDoubleCorrelation().prepare(series(1000, 256));
    }

    @Benchmark
    public double areaAllPairs2000x256() {
        double s = 0;
        int n = area.size();
        for (int i = 0; i < n; i++) {
            for (int j = i + 1; j < n; j++) {
                s += area.distance(i, j);
            }
        }
        return s;
    }

    @Benchmark
    public double correlationAllPairs1000x256() {
        double s = 0;
        int n = correlation.size();
        for (int i = 0; i < n; i++) {
            for (int j = i + 1; j < n; j++) {
                s += correlation.distance(i, j);
            }
        }
        return s;
    }
}
