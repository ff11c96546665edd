package macs.ofai.learning.comparison;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

import macs.ofai.learning.data.GenericTrajectory;

/**
 * The vector kernels give the bits of the scalar ones (the defined summation order), the lagged
 * dot products those of single dot products, the FFT cross sums the direct ones within the stated
 * tolerance, and the area batch's {@code within} stops early.
 */
class KernelsTest {

    /** The vector kernels, or a skip (a failure under CI=true) where the module is absent. */
    static Kernels vector() {
        boolean present = ModuleLayer.boot().findModule("jdk.incubator.vector").isPresent();
        if (!present) {
            if ("true".equals(System.getenv("CI"))) {
                fail("jdk.incubator.vector is not in the test JVM (CI=true): the surefire argLine must add it");
            }
            assumeTrue(false, "jdk.incubator.vector is absent: run the JVM with --add-modules jdk.incubator.vector");
        }
        assumeTrue(VectorKernels.INSTANCE != null, "no 256-bit vectors on this hardware");
        return VectorKernels.INSTANCE;
    }

    static final Kernels SCALAR = ScalarKernels.INSTANCE;

    /** Random data, and the edge cases: zeros, a constant, one non-zero value, huge and tiny values. */
    static double[] data(SplittableRandom r, int n, int kind) {
        double[] v = new double[n];
        for (int k = 0; k < n; k++) {
            v[k] = switch (kind) {
                case 0 -> 0.0;
                case 1 -> 2.5;
                case 2 -> k == n / 2 ? -3.0 : 0.0;
                case 3 -> r.nextDouble(-1e300, 1e300);
                case 4 -> r.nextDouble(-1e-300, 1e-300);
                case 5 -> -0.0;
                default -> r.nextGaussian() * (1 + r.nextInt(5)) + (r.nextBoolean() ? 3 : -1);
            };
        }
        return v;
    }

    static void same(double expected, double actual, String what) {
        if (Double.doubleToRawLongBits(expected) != Double.doubleToRawLongBits(actual)) {
            fail(what + ": scalar " + expected + " (" + Double.toHexString(expected) + ") vs vector " + actual
                    + " (" + Double.toHexString(actual) + ")");
        }
    }

    @Test
    void theBuildRunsTheVectorKernels() {
        Kernels v = vector();
        assertSame(v, Kernels.BEST, "Kernels.BEST should be the vector kernels where the module is present");
        assertEquals("vector", Kernels.BEST.name());
    }

    @Test
    void vectorAndScalarAreaAreBitEqual() {
        Kernels v = vector();
        SplittableRandom r = new SplittableRandom(1);
        for (int trial = 0; trial < 3000; trial++) {
            int n = trial < 300 ? trial % 150 : r.nextInt(1, 700);
            int xo = r.nextInt(9);
            int yo = r.nextInt(9);
            double[] x = data(r, n + xo, r.nextInt(9));
            double[] y = data(r, n + yo, r.nextInt(9));
            if (r.nextInt(4) == 0) {
                System.arraycopy(x, xo, y, yo, n); // equal series
            }
            double exact = SCALAR.area(x, xo, y, yo, n, Double.POSITIVE_INFINITY);
            same(exact, v.area(x, xo, y, yo, n, Double.POSITIVE_INFINITY), "area n=" + n);
            assertTrue(n == 0 || exact >= 0 && exact <= 1 || Double.isNaN(exact), "area " + exact);
            double exitAt = r.nextDouble() * 2 * n;
            double early = SCALAR.area(x, xo, y, yo, n, exitAt);
            same(early, v.area(x, xo, y, yo, n, exitAt), "area with exit n=" + n);
            assertTrue(early == Double.POSITIVE_INFINITY || early == exact, "an early exit returns infinity or the exact value");
            same(SCALAR.l1(x, xo, y, yo, n, exitAt), v.l1(x, xo, y, yo, n, exitAt), "l1 n=" + n);
            same(SCALAR.l1(x, xo, y, yo, n, Double.POSITIVE_INFINITY), v.l1(x, xo, y, yo, n, Double.POSITIVE_INFINITY), "l1");
            same(SCALAR.sumAbs(x, xo, n), v.sumAbs(x, xo, n), "sumAbs n=" + n);
            // without negative values: the formulation that sums only |x−y| per pair
            for (int k = 0; k < n; k++) {
                x[xo + k] = Math.abs(x[xo + k]);
                y[yo + k] = Math.abs(y[yo + k]);
            }
            double sx = SCALAR.nonNegativeSum(x, xo, n);
            double sy = SCALAR.nonNegativeSum(y, yo, n);
            assertTrue(sx >= 0 && sy >= 0);
            same(sx, v.nonNegativeSum(x, xo, n), "nonNegativeSum");
            double viaL1 = SCALAR.area(x, xo, sx, y, yo, sy, n, Double.POSITIVE_INFINITY);
            same(viaL1, v.area(x, xo, sx, y, yo, sy, n, Double.POSITIVE_INFINITY), "area via l1 n=" + n);
            same(SCALAR.area(x, xo, sx, y, yo, sy, n, exitAt), v.area(x, xo, sx, y, yo, sy, n, exitAt), "area via l1, exit");
            // the same distance as the direct sums, to rounding
            double direct = SCALAR.area(x, xo, y, yo, n, Double.POSITIVE_INFINITY);
            if (Double.isFinite(direct) && Double.isFinite(viaL1)) {
                assertEquals(direct, viaL1, 1e-12 * Math.max(1, n), "n=" + n);
            }
        }
    }

    @Test
    void oneSampleZerosAndConstantsHaveTheirHandComputedArea() {
        Kernels v = vector();
        for (Kernels k : List.of(SCALAR, v)) {
            assertEquals(0.0, k.area(new double[] {4}, 0, new double[] {4}, 0, 1, Double.POSITIVE_INFINITY));
            assertEquals(0.25, k.area(new double[] {3}, 0, new double[] {4}, 0, 1, Double.POSITIVE_INFINITY));
            assertEquals(0.0, k.area(new double[20], 0, new double[20], 0, 20, Double.POSITIVE_INFINITY));
            double[] ones = new double[37];
            Arrays.fill(ones, 1.0);
            assertEquals(1.0, k.area(new double[37], 0, ones, 0, 37, Double.POSITIVE_INFINITY));
            double[] twos = new double[37];
            Arrays.fill(twos, 2.0);
            assertEquals(0.5, k.area(ones, 0, twos, 0, 37, Double.POSITIVE_INFINITY));
            assertEquals(0.0, k.dot(ones, 0, twos, 0, 0));
            assertEquals(74.0, k.dot(ones, 0, twos, 0, 37));
        }
    }

    @Test
    void vectorAndScalarDotProductsAreBitEqualAndLaggedOnesEqualSingleOnes() {
        Kernels v = vector();
        SplittableRandom r = new SplittableRandom(2);
        for (int trial = 0; trial < 2000; trial++) {
            int n = trial < 200 ? trial % 100 : r.nextInt(1, 600);
            int xo = r.nextInt(9);
            int yo = r.nextInt(9);
            double[] x = data(r, n + xo, r.nextInt(9));
            double[] y = data(r, n + yo, r.nextInt(9));
            same(SCALAR.dot(x, xo, y, yo, n), v.dot(x, xo, y, yo, n), "dot n=" + n);
        }
        for (int trial = 0; trial < 400; trial++) {
            int n = r.nextInt(1, 400);
            double[] a = data(r, n, r.nextInt(9));
            double[] b = data(r, n, r.nextInt(9));
            int first = r.nextInt(n + 1);
            int count = r.nextInt(n - first + 2);
            int step = r.nextBoolean() ? 1 : -1;
            int off = step > 0 ? 0 : Math.max(count - 1, 0);
            double[] outS = new double[count];
            double[] outV = new double[count];
            SCALAR.lagDots(a, b, n, first, count, outS, off, step);
            v.lagDots(a, b, n, first, count, outV, off, step);
            for (int q = 0; q < count; q++) {
                int lag = first + q;
                double single = SCALAR.dot(a, 0, b, lag, n - lag);
                same(single, outS[off + step * q], "scalar lagDots lag " + lag + " n=" + n);
                same(single, outV[off + step * q], "vector lagDots lag " + lag + " n=" + n);
            }
        }
    }

    static GenericTrajectory<Double> series(double[] v) {
        long[] t = new long[v.length];
        for (int k = 0; k < v.length; k++) {
            t[k] = 10L * k;
        }
        return GenericTrajectory.ofDoubles("x", t, v);
    }

    @Test
    void vectorAndScalarCorrelationBatchesAreBitEqual() {
        Kernels v = vector();
        SplittableRandom r = new SplittableRandom(3);
        List<GenericTrajectory<Double>> ts = new ArrayList<>();
        for (int i = 0; i < 60; i++) {
            int n = 1 + (i < 20 ? i : r.nextInt(300));
            double[] d = data(r, n, i % 5 == 0 ? r.nextInt(9) : 9);
            ts.add(series(d));
        }
        var a = new ComparatorDoubleCorrelation.CorrelationBatch(ts, SCALAR);
        var b = new ComparatorDoubleCorrelation.CorrelationBatch(ts, v);
        for (int i = 0; i < ts.size(); i++) {
            for (int j = 0; j < ts.size(); j++) {
                same(a.distance(i, j), b.distance(i, j), "correlation " + i + "," + j);
                for (double th : new double[] {0.05, 0.2, 0.6}) {
                    assertEquals(a.distance(i, j) <= th, b.within(i, j, th));
                }
            }
        }
        var c = new ComparatorDoubleArea.AreaBatch(ts, SCALAR);
        var d = new ComparatorDoubleArea.AreaBatch(ts, v);
        for (int i = 0; i < ts.size(); i++) {
            for (int j = 0; j < ts.size(); j++) {
                same(c.distance(i, j), d.distance(i, j), "area " + i + "," + j);
            }
        }
    }

    /** The largest |r| of the series' windows' cross sums, to scale the tolerance. */
    @Test
    void fftCrossSumsEqualTheDirectOnesWithinTheStatedTolerance() {
        SplittableRandom r = new SplittableRandom(4);
        for (int trial = 0; trial < 40; trial++) {
            int n = trial < 10 ? 10 + trial * 37 : r.nextInt(10, 6000);
            double[] x = data(r, n, trial % 7 == 3 ? 2 : 9);
            double[] y = data(r, n, 9);
            if (trial % 3 == 0) {
                for (int k = 0; k < n; k++) {
                    y[k] = 5 * x[(k + 3) % n] + 0.01 * r.nextGaussian(); // a shifted copy
                }
            }
            var sx = new ComparatorDoubleCorrelation.Series(x);
            var sy = new ComparatorDoubleCorrelation.Series(y);
            int maxLag = sx.maxLag;
            double[] direct = new double[2 * maxLag + 1];
            ComparatorDoubleCorrelation.crossSums(sx, sy, SCALAR, direct);
            int size = Fft.size(n, maxLag);
            double[] fft = new double[2 * maxLag + 1];
            Fft.crossSums(sx.spectrum(size), sy.spectrum(size), size, maxLag, fft);
            double norm = Math.sqrt(SCALAR.dot(sx.c, 0, sx.c, 0, n) * SCALAR.dot(sy.c, 0, sy.c, 0, n));
            for (int k = 0; k < direct.length; k++) {
                double err = Math.abs(direct[k] - fft[k]);
                assertTrue(err <= 1e-13 * norm, "n=" + n + " lag " + (k - maxLag) + ": direct " + direct[k]
                        + " fft " + fft[k] + " (norm " + norm + ")");
            }
        }
    }

    @Test
    void longSeriesAreCorrelatedByFftWithinTheToleranceOfTheDirectKernel() {
        SplittableRandom r = new SplittableRandom(5);
        int n = 2333;
        assertTrue(ComparatorDoubleCorrelation.byFft(n));
        assertFalse(ComparatorDoubleCorrelation.byFft(1000));
        for (int trial = 0; trial < 12; trial++) {
            double[] x = data(r, n, 9);
            double[] y = new double[n];
            for (int k = 0; k < n; k++) {
                y[k] = trial % 2 == 0 ? x[Math.max(0, k - trial)] * 2 + r.nextGaussian() * 0.5 * trial : r.nextGaussian();
            }
            var sx = new ComparatorDoubleCorrelation.Series(x);
            var sy = new ComparatorDoubleCorrelation.Series(y);
            double fast = ComparatorDoubleCorrelation.distance(sx, sy);
            // the direct kernel: the same distance computed from direct cross sums
            double[] direct = new double[2 * sx.maxLag + 1];
            ComparatorDoubleCorrelation.crossSums(sx, sy, SCALAR, direct);
            double slow = ComparatorDoubleCorrelation.distanceFromCrossSums(sx, sy, direct);
            assertEquals(slow, fast, 1e-12, "trial " + trial);
            // pairwise and batch agree to the bit on the FFT path too
            var ts = List.of(series(x), series(y));
            assertEquals(new ComparatorDoubleCorrelation().compare(ts.get(0), ts.get(1)),
                    new ComparatorDoubleCorrelation().prepare(ts).distance(0, 1), 0.0);
        }
    }

    @Test
    void fftAndDirectCorrelationTakeTheSameClusteringDecisions() {
        SplittableRandom r = new SplittableRandom(8);
        int n = 1500;
        assertTrue(ComparatorDoubleCorrelation.byFft(n));
        List<ComparatorDoubleCorrelation.Series> ss = new ArrayList<>();
        for (int i = 0; i < 30; i++) {
            double[] v = new double[n];
            int kind = i % 3;
            int shift = r.nextInt(60);
            for (int k = 0; k < n; k++) {
                double x = (k + shift) / (double) n;
                v[k] = (kind == 0 ? Math.sin(6 * x) : kind == 1 ? x * x : Math.cos(17 * x)) + (0.05 + 0.1 * (i % 5)) * r.nextGaussian();
            }
            ss.add(new ComparatorDoubleCorrelation.Series(v));
        }
        int decisions = 0;
        for (var x : ss) {
            for (var y : ss) {
                double fast = ComparatorDoubleCorrelation.distance(x, y);
                double[] cross = new double[2 * x.maxLag + 1];
                ComparatorDoubleCorrelation.crossSums(x, y, SCALAR, cross);
                double direct = ComparatorDoubleCorrelation.distanceFromCrossSums(x, y, cross);
                assertEquals(direct, fast, 1e-12);
                for (double th : new double[] {0.02, 0.05, 0.1, 0.2, 0.4}) {
                    assertEquals(direct <= th, fast <= th, "threshold " + th + ": direct " + direct + ", fft " + fast);
                    assertEquals(direct <= th, ComparatorDoubleCorrelation.within(x, y, th, Kernels.BEST));
                    decisions++;
                }
            }
        }
        assertEquals(30 * 30 * 5, decisions);
    }

    /** Scalar kernels that count the terms the area kernels sum. */
    static final class Counting extends ScalarKernels {
        long terms;

        @Override
        double l1(double[] x, int xo, double[] y, int yo, int n, double exitAt) {
            return count(x, xo, y, yo, n, exitAt, super.l1(x, xo, y, yo, n, exitAt));
        }

        @Override
        double area(double[] x, int xo, double[] y, int yo, int n, double exitAt) {
            return count(x, xo, y, yo, n, exitAt, super.area(x, xo, y, yo, n, exitAt));
        }

        private double count(double[] x, int xo, double[] y, int yo, int n, double exitAt, double d) {
            // the kernel tests its exit every EXIT_BLOCK terms; an exit after b blocks summed b·EXIT_BLOCK
            if (d == Double.POSITIVE_INFINITY) {
                double l = 0;
                int k = 0;
                while (k < n) {
                    int end = Math.min(n, k + EXIT_BLOCK);
                    for (; k < end; k++) {
                        l += Math.abs(x[xo + k] - y[yo + k]);
                    }
                    if (l > exitAt * (1 + 1e-12)) {
                        break;
                    }
                }
                terms += k;
            } else {
                terms += n;
            }
            return d;
        }
    }

    @Test
    void areaBatchWithinStopsEarlyOnFarPairs() {
        SplittableRandom r = new SplittableRandom(6);
        List<GenericTrajectory<Double>> ts = new ArrayList<>();
        int n = 1024;
        for (int i = 0; i < 40; i++) {
            double[] d = new double[n];
            for (int k = 0; k < n; k++) {
                d[k] = r.nextGaussian(); // pure noise: every pair is far apart at 0.15
            }
            ts.add(series(d));
        }
        Counting counting = new Counting();
        var batch = new ComparatorDoubleArea.AreaBatch(ts, counting);
        long pairs = 0;
        for (int i = 0; i < ts.size(); i++) {
            for (int j = i + 1; j < ts.size(); j++) {
                assertFalse(batch.within(i, j, 0.15));
                assertEquals(batch.distance(i, j) <= 0.15, false);
                pairs++;
            }
        }
        // distance() sums everything: pairs·n; within() must have stopped after a few blocks (the bound
        // is passed after about 2 of 16 here)
        long withinTerms = counting.terms - pairs * n;
        assertTrue(withinTerms <= pairs * 4L * Kernels.EXIT_BLOCK,
                "within summed " + withinTerms + " terms for " + pairs + " pairs of " + n + " samples: no early exit");
        // and the answers are exact for pairs that are within
        assertTrue(batch.within(3, 3, 0.0));
    }

    @Test
    void rowsOfFourAreFourSingleL1s() {
        Kernels v = vector();
        SplittableRandom r = new SplittableRandom(9);
        double[] out = new double[7];
        for (int trial = 0; trial < 3000; trial++) {
            int n = trial < 300 ? trial % 150 : r.nextInt(1, 700);
            int xo = r.nextInt(9);
            double[] x = data(r, n + xo, r.nextInt(9));
            // four rows of one array, at any offsets: apart, overlapping, or x itself
            double[] y = data(r, 4 * n + 20, r.nextInt(9));
            int[] yo = new int[4];
            for (int q = 0; q < 4; q++) {
                yo[q] = r.nextInt(3 * n + 21);
                if (r.nextInt(5) == 0) {
                    System.arraycopy(x, xo, y, yo[q], n); // a row equal to x
                }
            }
            int off = r.nextInt(4);
            Arrays.fill(out, -7.0);
            v.l1Rows4(x, xo, y, yo[0], yo[1], yo[2], yo[3], n, out, off);
            for (int q = 0; q < 4; q++) {
                same(SCALAR.l1(x, xo, y, yo[q], n, Double.POSITIVE_INFINITY), out[off + q], "row " + q + " n=" + n);
            }
            for (int k = 0; k < out.length; k++) {
                if (k < off || k >= off + 4) {
                    assertEquals(-7.0, out[k], "l1Rows4 wrote outside its four outputs");
                }
            }
            double[] scalar = new double[4];
            SCALAR.l1Rows4(x, xo, y, yo[0], yo[1], yo[2], yo[3], n, scalar, 0);
            assertTrue(Arrays.equals(scalar, Arrays.copyOfRange(out, off, off + 4)), "scalar rows of four");
        }
    }

    /** Scalar kernels that count the rows summed four at a time. */
    static final class CountingRows extends ScalarKernels {
        long rows;

        @Override
        void l1Rows4(double[] x, int xo, double[] y, int yo0, int yo1, int yo2, int yo3, int n, double[] out, int off) {
            rows += 4;
            super.l1Rows4(x, xo, y, yo0, yo1, yo2, yo3, n, out, off);
        }
    }

    @Test
    void areaBatchRowsAreItsPairsToTheBit() {
        SplittableRandom r = new SplittableRandom(10);
        for (int trial = 0; trial < 60; trial++) {
            List<GenericTrajectory<Double>> ts = new ArrayList<>();
            int size = r.nextInt(1, 40);
            int n = trial % 3 == 0 ? r.nextInt(1, 40) : 256;
            for (int i = 0; i < size; i++) {
                int len = trial % 4 == 1 && r.nextInt(3) == 0 ? r.nextInt(0, 300) : n; // some lengths differ
                double[] d = data(r, len, r.nextInt(9));
                if (trial % 2 == 0 || r.nextInt(6) > 0) {
                    for (int k = 0; k < len; k++) {
                        d[k] = Math.abs(d[k]); // mostly without negative values: the rows-of-four path
                    }
                }
                ts.add(series(d));
            }
            CountingRows counting = new CountingRows();
            List<DistanceBatch> batches = new ArrayList<>(List.of(new ComparatorDoubleArea.AreaBatch(ts, counting),
                    new ComparatorDoubleArea.AreaBatch(ts, SCALAR)));
            if (ModuleLayer.boot().findModule("jdk.incubator.vector").isPresent() && VectorKernels.INSTANCE != null) {
                batches.add(new ComparatorDoubleArea.AreaBatch(ts, VectorKernels.INSTANCE));
            }
            for (DistanceBatch batch : batches) {
                for (int round = 0; round < 8; round++) {
                    int iFrom = r.nextInt(size + 1);
                    int iTo = r.nextInt(iFrom, size + 1);
                    int jFrom = r.nextInt(size + 1);
                    int jTo = r.nextInt(jFrom, size + 1);
                    int w = jTo - jFrom;
                    int off = r.nextInt(3);
                    double[] out = new double[off + (iTo - iFrom) * w + 2];
                    Arrays.fill(out, -7.0);
                    batch.distances(iFrom, iTo, jFrom, jTo, out, off);
                    for (int i = iFrom; i < iTo; i++) {
                        for (int j = jFrom; j < jTo; j++) {
                            same(batch.distance(i, j), out[off + (i - iFrom) * w + (j - jFrom)],
                                    "trial " + trial + " row " + i + " column " + j);
                        }
                    }
                    for (int k = 0; k < out.length; k++) {
                        if (k < off || k >= off + (iTo - iFrom) * w) {
                            assertEquals(-7.0, out[k], "distances wrote outside its block");
                        }
                    }
                }
            }
            if (trial % 2 == 0 && n == 256 && size >= 4) {
                // every row is uniform and without negative values: the whole matrix goes four rows at a time
                counting.rows = 0;
                batches.get(0).distances(0, size, 0, size, new double[size * size], 0);
                assertEquals((long) (size & -4) * size, counting.rows, "pairs summed four at a time");
                assertTrue(counting.rows > 0, "trial " + trial + ": uniform rows without negative values never took the rows-of-four path");
            }
        }
        var batch = new ComparatorDoubleArea().prepare(List.of(series(new double[] {1, 2}), series(new double[] {2, 1})));
        double[] out = new double[4];
        org.junit.jupiter.api.Assertions.assertThrows(IndexOutOfBoundsException.class, () -> batch.distances(0, 1, 0, 3, out, 0));
        org.junit.jupiter.api.Assertions.assertThrows(IndexOutOfBoundsException.class, () -> batch.distances(0, 3, 0, 1, out, 0));
        org.junit.jupiter.api.Assertions.assertThrows(IndexOutOfBoundsException.class, () -> batch.distances(0, 2, 0, 2, out, 1));
        org.junit.jupiter.api.Assertions.assertThrows(IndexOutOfBoundsException.class, () -> batch.distances(1, 0, 0, 2, out, 0));
        batch.distances(0, 2, 0, 2, out, 0);
        assertEquals(0.0, out[0]);
        assertEquals(batch.distance(0, 1), out[1]);
        assertEquals(batch.distance(1, 0), out[2]);
        assertEquals(0.0, out[3]);
    }

    /** The block sums of the correlation bound as first written, square roots and sums per block. */
    private static double[] referenceBound(ComparatorDoubleCorrelation.Series x, int n, int maxLag) {
        int blocks = ComparatorDoubleCorrelation.BOUND_BLOCKS;
        double[] out = new double[(2 * maxLag + 1) * blocks];
        for (int w = 0; w <= 2 * maxLag; w++) {
            int a = w <= maxLag ? w : w - maxLag;
            int start = w <= maxLag ? 0 : a;
            int m = n - a;
            int base = w * blocks;
            if (m < blocks || x.windowConstant[w]) {
                Arrays.fill(out, base, base + blocks, Double.NaN);
                continue;
            }
            double mean = x.windowSum[w] / m;
            double sd = Math.sqrt(x.windowVar[w]) / m;
            for (int b = 0; b < blocks; b++) {
                int from = start + (int) ((long) b * m / blocks);
                int to = start + (int) ((long) (b + 1) * m / blocks);
                int width = to - from;
                out[base + b] = ((x.sum(from, width) - width * mean) / sd) / Math.sqrt(width);
            }
        }
        return out;
    }

    @Test
    void correlationBoundsFromTheSharedBlockLayoutAreThoseComputedPerSeries() {
        SplittableRandom r = new SplittableRandom(11);
        for (int trial = 0; trial < 200; trial++) {
            int n = trial < 40 ? 1 + trial : r.nextInt(2, 700);
            List<GenericTrajectory<Double>> ts = new ArrayList<>();
            for (int i = 0; i < 5; i++) {
                double[] v = data(r, n, r.nextInt(9));
                if (i == 4 && n > 4) {
                    Arrays.fill(v, n / 2, n, 1.5); // a constant tail: constant windows
                }
                ts.add(series(v));
            }
            var batch = (ComparatorDoubleCorrelation.CorrelationBatch) new ComparatorDoubleCorrelation().prepare(ts);
            int maxLag = ComparatorDoubleCorrelation.maxLag(n);
            for (int i = 0; i < ts.size(); i++) {
                double[] values = new double[n];
                for (int k = 0; k < n; k++) {
                    values[k] = ts.get(i).getDouble(k);
                }
                double[] expected = referenceBound(new ComparatorDoubleCorrelation.Series(values), n, maxLag);
                double[] actual = batch.boundOf(i);
                assertEquals(expected.length, actual.length);
                for (int k = 0; k < expected.length; k++) {
                    same(expected[k], actual[k], "n=" + n + " series " + i + " entry " + k);
                }
            }
        }
    }
}
