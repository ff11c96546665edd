package macs.ofai.learning.comparison;

/**
 * The kernels in plain Java, in the defined order of {@link Kernels} (8 partial sums kept in
 * locals): where the Vector API is absent, and the reference the vector kernels are tested
 * against.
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
        double[] l = new double[LANES];
        double[] h = new double[LANES];
        int full = n & -LANES;
        int k = 0;
        while (k < full) {
            int end = Math.min(full, k + EXIT_BLOCK);
            for (; k < end; k += LANES) {
                for (int j = 0; j < LANES; j++) {
                    double a = x[xo + k + j];
                    double b = y[yo + k + j];
                    l[j] += Math.abs(a - b);
                    h[j] += Math.max(Math.abs(a), Math.abs(b));
                }
            }
            if (join(l) > exitAt) {
                return Double.POSITIVE_INFINITY;
            }
        }
        double l1 = join(l);
        double max = join(h);
        for (; k < n; k++) {
            double a = x[xo + k];
            double b = y[yo + k];
            l1 += Math.abs(a - b);
            max += Math.max(Math.abs(a), Math.abs(b));
        }
        if (l1 > exitAt) {
            return Double.POSITIVE_INFINITY;
        }
        return max == 0.0 ? 0.0 : Math.min(1.0, l1 / max);
    }

    @Override
    double l1(double[] x, int xo, double[] y, int yo, int n, double exitAt) {
        double[] l = new double[LANES];
        int full = n & -LANES;
        int k = 0;
        while (k < full) {
            int end = Math.min(full, k + EXIT_BLOCK);
            for (; k < end; k += LANES) {
                for (int j = 0; j < LANES; j++) {
                    l[j] += Math.abs(x[xo + k + j] - y[yo + k + j]);
                }
            }
            if (join(l) > exitAt) {
                return Double.POSITIVE_INFINITY;
            }
        }
        double s = join(l);
        for (; k < n; k++) {
            s += Math.abs(x[xo + k] - y[yo + k]);
        }
        return s > exitAt ? Double.POSITIVE_INFINITY : s;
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
        double[] p = new double[LANES];
        int full = m & -LANES;
        int k = 0;
        for (; k < full; k += LANES) {
            for (int j = 0; j < LANES; j++) {
                p[j] = Math.fma(x[xo + k + j], y[yo + k + j], p[j]);
            }
        }
        double s = join(p);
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
