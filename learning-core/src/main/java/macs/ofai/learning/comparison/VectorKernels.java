package macs.ofai.learning.comparison;

import jdk.incubator.vector.DoubleVector;
import jdk.incubator.vector.VectorOperators;
import jdk.incubator.vector.VectorSpecies;

/**
 * The kernels on the JDK's Vector API: two 4-lane vectors hold the 8 partial sums of the defined
 * order of {@link Kernels} (lanes 0–3 and 4–7), so the results are those of {@link ScalarKernels}
 * to the bit. Loaded only where the module {@code jdk.incubator.vector} is present; {@link #INSTANCE}
 * is null where the hardware has no 256-bit vectors (emulated ones would be slower than scalar).
 */
final class VectorKernels extends Kernels {
    private static final VectorSpecies<Double> S = DoubleVector.SPECIES_256;

    static final VectorKernels INSTANCE =
            DoubleVector.SPECIES_PREFERRED.vectorBitSize() >= 256 ? new VectorKernels() : null;

    /** Lags computed together by {@link #lagDots}: one load of {@code a} serves all of them. */
    private static final int LAG_BLOCK = 4;

    private VectorKernels() {
    }

    @Override
    String name() {
        return "vector";
    }

    /** The defined join of partial sums {@code lo} (p0..p3) and {@code hi} (p4..p7). */
    private static double join(DoubleVector lo, DoubleVector hi) {
        DoubleVector q = lo.add(hi);
        return (q.lane(0) + q.lane(2)) + (q.lane(1) + q.lane(3));
    }

    @Override
    double area(double[] x, int xo, double[] y, int yo, int n, double exitAt) {
        DoubleVector l0 = DoubleVector.zero(S);
        DoubleVector l1 = l0;
        DoubleVector h0 = l0;
        DoubleVector h1 = l0;
        int full = n & -LANES;
        int k = 0;
        while (k < full) {
            int end = Math.min(full, k + EXIT_BLOCK);
            for (; k < end; k += LANES) {
                DoubleVector a0 = DoubleVector.fromArray(S, x, xo + k);
                DoubleVector b0 = DoubleVector.fromArray(S, y, yo + k);
                DoubleVector a1 = DoubleVector.fromArray(S, x, xo + k + 4);
                DoubleVector b1 = DoubleVector.fromArray(S, y, yo + k + 4);
                l0 = l0.add(a0.sub(b0).lanewise(VectorOperators.ABS));
                l1 = l1.add(a1.sub(b1).lanewise(VectorOperators.ABS));
                h0 = h0.add(a0.lanewise(VectorOperators.ABS).max(b0.lanewise(VectorOperators.ABS)));
                h1 = h1.add(a1.lanewise(VectorOperators.ABS).max(b1.lanewise(VectorOperators.ABS)));
            }
            if (join(l0, l1) > exitAt) {
                return Double.POSITIVE_INFINITY;
            }
        }
        double l = join(l0, l1);
        double max = join(h0, h1);
        for (; k < n; k++) {
            double a = x[xo + k];
            double b = y[yo + k];
            l += Math.abs(a - b);
            max += Math.max(Math.abs(a), Math.abs(b));
        }
        if (l > exitAt) {
            return Double.POSITIVE_INFINITY;
        }
        return max == 0.0 ? 0.0 : Math.min(1.0, l / max);
    }

    @Override
    double dot(double[] x, int xo, double[] y, int yo, int m) {
        DoubleVector p0 = DoubleVector.zero(S);
        DoubleVector p1 = p0;
        int full = m & -LANES;
        int k = 0;
        for (; k < full; k += LANES) {
            p0 = DoubleVector.fromArray(S, x, xo + k).fma(DoubleVector.fromArray(S, y, yo + k), p0);
            p1 = DoubleVector.fromArray(S, x, xo + k + 4).fma(DoubleVector.fromArray(S, y, yo + k + 4), p1);
        }
        return tail(x, xo, y, yo, k, m, join(p0, p1));
    }

    private static double tail(double[] x, int xo, double[] y, int yo, int k, int m, double s) {
        for (; k < m; k++) {
            s = Math.fma(x[xo + k], y[yo + k], s);
        }
        return s;
    }

    /**
     * Finishes the dot product of lag {@code lag} whose partial sums hold the terms before
     * {@code k}: the remaining whole groups of 8, the join, the tail.
     */
    private static double finish(double[] a, double[] b, int lag, int n, int k, DoubleVector p0, DoubleVector p1) {
        int m = n - lag;
        int full = m & -LANES;
        for (; k < full; k += LANES) {
            p0 = DoubleVector.fromArray(S, a, k).fma(DoubleVector.fromArray(S, b, lag + k), p0);
            p1 = DoubleVector.fromArray(S, a, k + 4).fma(DoubleVector.fromArray(S, b, lag + k + 4), p1);
        }
        return tail(a, 0, b, lag, k, m, join(p0, p1));
    }

    @Override
    void lagDots(double[] a, double[] b, int n, int firstLag, int count, double[] out, int off, int step) {
        checkLags(n, firstLag, count);
        int q = 0;
        for (; q + LAG_BLOCK <= count; q += LAG_BLOCK) {
            int lag = firstLag + q;
            // the groups of 8 that all four lags have: a's loads are shared
            int common = (n - lag - (LAG_BLOCK - 1)) & -LANES;
            DoubleVector zero = DoubleVector.zero(S);
            DoubleVector s00 = zero;
            DoubleVector s01 = zero;
            DoubleVector s10 = zero;
            DoubleVector s11 = zero;
            DoubleVector s20 = zero;
            DoubleVector s21 = zero;
            DoubleVector s30 = zero;
            DoubleVector s31 = zero;
            int k = 0;
            for (; k < common; k += LANES) {
                DoubleVector x0 = DoubleVector.fromArray(S, a, k);
                DoubleVector x1 = DoubleVector.fromArray(S, a, k + 4);
                int j = lag + k;
                s00 = x0.fma(DoubleVector.fromArray(S, b, j), s00);
                s01 = x1.fma(DoubleVector.fromArray(S, b, j + 4), s01);
                s10 = x0.fma(DoubleVector.fromArray(S, b, j + 1), s10);
                s11 = x1.fma(DoubleVector.fromArray(S, b, j + 5), s11);
                s20 = x0.fma(DoubleVector.fromArray(S, b, j + 2), s20);
                s21 = x1.fma(DoubleVector.fromArray(S, b, j + 6), s21);
                s30 = x0.fma(DoubleVector.fromArray(S, b, j + 3), s30);
                s31 = x1.fma(DoubleVector.fromArray(S, b, j + 7), s31);
            }
            out[off + step * q] = finish(a, b, lag, n, k, s00, s01);
            out[off + step * (q + 1)] = finish(a, b, lag + 1, n, k, s10, s11);
            out[off + step * (q + 2)] = finish(a, b, lag + 2, n, k, s20, s21);
            out[off + step * (q + 3)] = finish(a, b, lag + 3, n, k, s30, s31);
        }
        for (; q < count; q++) {
            int lag = firstLag + q;
            out[off + step * q] = dot(a, 0, b, lag, n - lag);
        }
    }
}
