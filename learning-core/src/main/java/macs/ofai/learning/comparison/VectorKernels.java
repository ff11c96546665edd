package macs.ofai.learning.comparison;

import jdk.incubator.vector.DoubleVector;
import jdk.incubator.vector.VectorMask;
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
        int block = exitAt == Double.POSITIVE_INFINITY ? full : EXIT_BLOCK;
        while (k < full) {
            int end = Math.min(full, k + block);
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
    double l1(double[] x, int xo, double[] y, int yo, int n, double exitAt) {
        if (exitAt == Double.POSITIVE_INFINITY) {
            return l1All(x, xo, y, yo, n);
        }
        DoubleVector l0 = DoubleVector.zero(S);
        DoubleVector l1 = l0;
        int full = n & -LANES;
        int k = 0;
        while (k < full) {
            int end = Math.min(full, k + EXIT_BLOCK);
            for (; k < end; k += LANES) {
                l0 = l0.add(DoubleVector.fromArray(S, x, xo + k).sub(DoubleVector.fromArray(S, y, yo + k))
                        .lanewise(VectorOperators.ABS));
                l1 = l1.add(DoubleVector.fromArray(S, x, xo + k + 4).sub(DoubleVector.fromArray(S, y, yo + k + 4))
                        .lanewise(VectorOperators.ABS));
            }
            if (join(l0, l1) > exitAt) {
                return Double.POSITIVE_INFINITY;
            }
        }
        double s = l1Tail(x, xo, y, yo, k, n, join(l0, l1));
        return s > exitAt ? Double.POSITIVE_INFINITY : s;
    }

    /**
     * {@code l1} without an exit bound: one counted loop, nothing tested inside it, which C2
     * compiles with the least set-up (a pair of 256 samples spends about as much entering its
     * loop as summing).
     */
    private static double l1All(double[] x, int xo, double[] y, int yo, int n) {
        DoubleVector l0 = DoubleVector.zero(S);
        DoubleVector l1 = l0;
        int full = n & -LANES;
        for (int k = 0; k < full; k += LANES) {
            l0 = l0.add(DoubleVector.fromArray(S, x, xo + k).sub(DoubleVector.fromArray(S, y, yo + k))
                    .lanewise(VectorOperators.ABS));
            l1 = l1.add(DoubleVector.fromArray(S, x, xo + k + 4).sub(DoubleVector.fromArray(S, y, yo + k + 4))
                    .lanewise(VectorOperators.ABS));
        }
        return l1Tail(x, xo, y, yo, full, n, join(l0, l1));
    }

    @Override
    void l1Rows4(double[] x, int xo, double[] y, int yo0, int yo1, int yo2, int yo3, int n, double[] out, int off) {
        DoubleVector a0 = DoubleVector.zero(S);
        DoubleVector a1 = a0;
        DoubleVector b0 = a0;
        DoubleVector b1 = a0;
        DoubleVector c0 = a0;
        DoubleVector c1 = a0;
        DoubleVector d0 = a0;
        DoubleVector d1 = a0;
        int full = n & -LANES;
        for (int k = 0; k < full; k += LANES) {
            DoubleVector x0 = DoubleVector.fromArray(S, x, xo + k);
            DoubleVector x1 = DoubleVector.fromArray(S, x, xo + k + 4);
            a0 = a0.add(x0.sub(DoubleVector.fromArray(S, y, yo0 + k)).lanewise(VectorOperators.ABS));
            a1 = a1.add(x1.sub(DoubleVector.fromArray(S, y, yo0 + k + 4)).lanewise(VectorOperators.ABS));
            b0 = b0.add(x0.sub(DoubleVector.fromArray(S, y, yo1 + k)).lanewise(VectorOperators.ABS));
            b1 = b1.add(x1.sub(DoubleVector.fromArray(S, y, yo1 + k + 4)).lanewise(VectorOperators.ABS));
            c0 = c0.add(x0.sub(DoubleVector.fromArray(S, y, yo2 + k)).lanewise(VectorOperators.ABS));
            c1 = c1.add(x1.sub(DoubleVector.fromArray(S, y, yo2 + k + 4)).lanewise(VectorOperators.ABS));
            d0 = d0.add(x0.sub(DoubleVector.fromArray(S, y, yo3 + k)).lanewise(VectorOperators.ABS));
            d1 = d1.add(x1.sub(DoubleVector.fromArray(S, y, yo3 + k + 4)).lanewise(VectorOperators.ABS));
        }
        out[off] = l1Tail(x, xo, y, yo0, full, n, join(a0, a1));
        out[off + 1] = l1Tail(x, xo, y, yo1, full, n, join(b0, b1));
        out[off + 2] = l1Tail(x, xo, y, yo2, full, n, join(c0, c1));
        out[off + 3] = l1Tail(x, xo, y, yo3, full, n, join(d0, d1));
    }

    /** Adds the terms {@code k ≥ from} of {@code Σ|x−y|} one by one to {@code s}, the defined order's tail. */
    private static double l1Tail(double[] x, int xo, double[] y, int yo, int from, int n, double s) {
        for (int k = from; k < n; k++) {
            s += Math.abs(x[xo + k] - y[yo + k]);
        }
        return s;
    }

    @Override
    double sumAbs(double[] x, int xo, int n) {
        DoubleVector l0 = DoubleVector.zero(S);
        DoubleVector l1 = l0;
        int full = n & -LANES;
        int k = 0;
        for (; k < full; k += LANES) {
            l0 = l0.add(DoubleVector.fromArray(S, x, xo + k).lanewise(VectorOperators.ABS));
            l1 = l1.add(DoubleVector.fromArray(S, x, xo + k + 4).lanewise(VectorOperators.ABS));
        }
        double s = join(l0, l1);
        for (; k < n; k++) {
            s += Math.abs(x[xo + k]);
        }
        return s;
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
     * Finishes the dot product of lag {@code lag} whose 8 partial sums, holding the terms before
     * {@code k}, are {@code p[from..from+8)}: the remaining whole groups of 8 (at most one here),
     * the join, the tail. Scalar: lane by lane it is the same arithmetic.
     */
    private static double finish(double[] a, double[] b, int lag, int n, int k, double[] p, int from) {
        int m = n - lag;
        int full = m & -LANES;
        for (; k < full; k += LANES) {
            for (int j = 0; j < LANES; j++) {
                p[from + j] = Math.fma(a[k + j], b[lag + k + j], p[from + j]);
            }
        }
        double s = Kernels.join(p[from], p[from + 1], p[from + 2], p[from + 3], p[from + 4], p[from + 5],
                p[from + 6], p[from + 7]);
        return tail(a, 0, b, lag, k, m, s);
    }

    @Override
    double maxCorrelation(double[] cross, double[] m, double[] sx, double[] vx, double[] sy, double[] vy, int count) {
        DoubleVector zero = DoubleVector.zero(S);
        DoubleVector best = zero;
        int t = 0;
        for (; t + 4 <= count; t += 4) {
            DoubleVector xv = DoubleVector.fromArray(S, vx, t);
            DoubleVector yv = DoubleVector.fromArray(S, vy, t);
            DoubleVector num = DoubleVector.fromArray(S, m, t).mul(DoubleVector.fromArray(S, cross, t))
                    .sub(DoubleVector.fromArray(S, sx, t).mul(DoubleVector.fromArray(S, sy, t)));
            DoubleVector r = num.div(xv.mul(yv).lanewise(VectorOperators.SQRT));
            VectorMask<Double> cx = xv.compare(VectorOperators.LT, 0.0);
            VectorMask<Double> cy = yv.compare(VectorOperators.LT, 0.0);
            r = r.blend(0.0, cx.or(cy)).blend(1.0, cx.and(cy));
            DoubleVector c = zero.blend(r.min(1.0), r.compare(VectorOperators.GT, 0.0));
            best = best.max(c);
        }
        double b = Math.max(Math.max(best.lane(0), best.lane(1)), Math.max(best.lane(2), best.lane(3)));
        for (; t < count; t++) {
            b = Math.max(b, correlation(m[t], cross[t], sx[t], vx[t], sy[t], vy[t]));
        }
        return b;
    }

    @Override
    void lagDots(double[] a, double[] b, int n, int firstLag, int count, double[] out, int off, int step) {
        checkLags(n, firstLag, count);
        double[] partial = new double[LAG_BLOCK * LANES];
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
            // vectors passed to a method that is not inlined would be boxed: hand over arrays
            s00.intoArray(partial, 0);
            s01.intoArray(partial, 4);
            s10.intoArray(partial, 8);
            s11.intoArray(partial, 12);
            s20.intoArray(partial, 16);
            s21.intoArray(partial, 20);
            s30.intoArray(partial, 24);
            s31.intoArray(partial, 28);
            for (int i = 0; i < LAG_BLOCK; i++) {
                out[off + step * (q + i)] = finish(a, b, lag + i, n, k, partial, i * LANES);
            }
        }
        for (; q < count; q++) {
            int lag = firstLag + q;
            out[off + step * q] = dot(a, 0, b, lag, n - lag);
        }
    }
}
