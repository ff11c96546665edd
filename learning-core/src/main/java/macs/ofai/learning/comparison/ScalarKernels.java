package macs.ofai.learning.comparison;

/**
 * The kernels in plain Java, in the defined order of {@link Kernels} (the 8 partial sums in
 * locals, so that they stay in registers): where the Vector API is absent, and the reference the
 * vector kernels are tested against. Not final: tests count what it sums.
 */
class ScalarKernels extends Kernels {
    static final ScalarKernels INSTANCE = new ScalarKernels();

    ScalarKernels() {
    }

    @Override
    String name() {
        return "scalar";
    }

    @Override
    double area(double[] x, int xo, double[] y, int yo, int n, double exitAt) {
        double l0 = 0, l1 = 0, l2 = 0, l3 = 0, l4 = 0, l5 = 0, l6 = 0, l7 = 0;
        double h0 = 0, h1 = 0, h2 = 0, h3 = 0, h4 = 0, h5 = 0, h6 = 0, h7 = 0;
        int full = n & -LANES;
        int k = 0;
        while (k < full) {
            int end = Math.min(full, k + EXIT_BLOCK);
            for (; k < end; k += LANES) {
                int i = xo + k;
                int j = yo + k;
                l0 += Math.abs(x[i] - y[j]);
                l1 += Math.abs(x[i + 1] - y[j + 1]);
                l2 += Math.abs(x[i + 2] - y[j + 2]);
                l3 += Math.abs(x[i + 3] - y[j + 3]);
                l4 += Math.abs(x[i + 4] - y[j + 4]);
                l5 += Math.abs(x[i + 5] - y[j + 5]);
                l6 += Math.abs(x[i + 6] - y[j + 6]);
                l7 += Math.abs(x[i + 7] - y[j + 7]);
                h0 += Math.max(Math.abs(x[i]), Math.abs(y[j]));
                h1 += Math.max(Math.abs(x[i + 1]), Math.abs(y[j + 1]));
                h2 += Math.max(Math.abs(x[i + 2]), Math.abs(y[j + 2]));
                h3 += Math.max(Math.abs(x[i + 3]), Math.abs(y[j + 3]));
                h4 += Math.max(Math.abs(x[i + 4]), Math.abs(y[j + 4]));
                h5 += Math.max(Math.abs(x[i + 5]), Math.abs(y[j + 5]));
                h6 += Math.max(Math.abs(x[i + 6]), Math.abs(y[j + 6]));
                h7 += Math.max(Math.abs(x[i + 7]), Math.abs(y[j + 7]));
            }
            if (join(l0, l1, l2, l3, l4, l5, l6, l7) > exitAt) {
                return Double.POSITIVE_INFINITY;
            }
        }
        double l = join(l0, l1, l2, l3, l4, l5, l6, l7);
        double max = join(h0, h1, h2, h3, h4, h5, h6, h7);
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
        double l0 = 0, l1 = 0, l2 = 0, l3 = 0, l4 = 0, l5 = 0, l6 = 0, l7 = 0;
        int full = n & -LANES;
        int k = 0;
        while (k < full) {
            int end = Math.min(full, k + EXIT_BLOCK);
            for (; k < end; k += LANES) {
                int i = xo + k;
                int j = yo + k;
                l0 += Math.abs(x[i] - y[j]);
                l1 += Math.abs(x[i + 1] - y[j + 1]);
                l2 += Math.abs(x[i + 2] - y[j + 2]);
                l3 += Math.abs(x[i + 3] - y[j + 3]);
                l4 += Math.abs(x[i + 4] - y[j + 4]);
                l5 += Math.abs(x[i + 5] - y[j + 5]);
                l6 += Math.abs(x[i + 6] - y[j + 6]);
                l7 += Math.abs(x[i + 7] - y[j + 7]);
            }
            if (join(l0, l1, l2, l3, l4, l5, l6, l7) > exitAt) {
                return Double.POSITIVE_INFINITY;
            }
        }
        double s = join(l0, l1, l2, l3, l4, l5, l6, l7);
        for (; k < n; k++) {
            s += Math.abs(x[xo + k] - y[yo + k]);
        }
        return s > exitAt ? Double.POSITIVE_INFINITY : s;
    }

    /** Four calls of {@link #l1}: the reference the vector version is tested against. */
    @Override
    void l1Rows4(double[] x, int xo, double[] y, int yo0, int yo1, int yo2, int yo3, int n, double[] out, int off) {
        out[off] = l1(x, xo, y, yo0, n, Double.POSITIVE_INFINITY);
        out[off + 1] = l1(x, xo, y, yo1, n, Double.POSITIVE_INFINITY);
        out[off + 2] = l1(x, xo, y, yo2, n, Double.POSITIVE_INFINITY);
        out[off + 3] = l1(x, xo, y, yo3, n, Double.POSITIVE_INFINITY);
    }

    @Override
    double sumAbs(double[] x, int xo, int n) {
        double[] l = new double[LANES];
        int full = n & -LANES;
        int k = 0;
        for (; k < full; k += LANES) {
            for (int j = 0; j < LANES; j++) {
                l[j] += Math.abs(x[xo + k + j]);
            }
        }
        double s = join(l);
        for (; k < n; k++) {
            s += Math.abs(x[xo + k]);
        }
        return s;
    }

    private static double join(double[] p) {
        return join(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7]);
    }

    @Override
    double dot(double[] x, int xo, double[] y, int yo, int m) {
        double p0 = 0, p1 = 0, p2 = 0, p3 = 0, p4 = 0, p5 = 0, p6 = 0, p7 = 0;
        int full = m & -LANES;
        int k = 0;
        for (; k < full; k += LANES) {
            int i = xo + k;
            int j = yo + k;
            p0 = Math.fma(x[i], y[j], p0);
            p1 = Math.fma(x[i + 1], y[j + 1], p1);
            p2 = Math.fma(x[i + 2], y[j + 2], p2);
            p3 = Math.fma(x[i + 3], y[j + 3], p3);
            p4 = Math.fma(x[i + 4], y[j + 4], p4);
            p5 = Math.fma(x[i + 5], y[j + 5], p5);
            p6 = Math.fma(x[i + 6], y[j + 6], p6);
            p7 = Math.fma(x[i + 7], y[j + 7], p7);
        }
        double s = join(p0, p1, p2, p3, p4, p5, p6, p7);
        for (; k < m; k++) {
            s = Math.fma(x[xo + k], y[yo + k], s);
        }
        return s;
    }

    @Override
    double maxCorrelation(double[] cross, double[] m, double[] sx, double[] vx, double[] sy, double[] vy, int count) {
        double best = 0.0;
        for (int t = 0; t < count; t++) {
            best = Math.max(best, correlation(m[t], cross[t], sx[t], vx[t], sy[t], vy[t]));
        }
        return best;
    }

    @Override
    void lagDots(double[] a, double[] b, int n, int firstLag, int count, double[] out, int off, int step) {
        checkLags(n, firstLag, count);
        for (int q = 0; q < count; q++) {
            int lag = firstLag + q;
            out[off + step * q] = dot(a, 0, b, lag, n - lag);
        }
    }
}
