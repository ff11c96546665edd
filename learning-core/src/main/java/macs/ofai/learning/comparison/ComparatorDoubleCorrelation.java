package macs.ofai.learning.comparison;

import java.util.List;

import macs.ofai.learning.data.GenericTrajectory;

/**
 * Compares trajectories of {@link Double} by shape (spec 2.4, "cross-correlation"):
 * {@code d = 1 − max(0, max_lag r(lag))}, where {@code r(lag)} is the Pearson correlation of the
 * overlapping parts of the two trajectories shifted by {@code lag}, over {@code |lag| ≤ 10 %} of the
 * common length (DESIGN 4). A constant trajectory correlates 1 with a constant one and 0 with any
 * other; so scale and offset never matter, shape does.
 *
 * <p>Per lag, the overlap's sums and sums of squares come from prefix sums computed once per
 * trajectory; only the cross sum is computed per pair and lag: O(n · lags) a pair. The batch's
 * {@code within} stops at the first lag that brings the distance under the threshold.
 */
public final class ComparatorDoubleCorrelation implements Comparator<Double> {

    /** Default threshold: correlation of at least 0.8 at some small lag is "the same shape". */
    public static final double DEFAULT_THRESHOLD = 0.2;

    /** The largest lag, as a fraction of the common length. */
    public static final double MAX_LAG_FRACTION = 0.1;

    /** Relative variance under which an overlap counts as constant. */
    private static final double CONSTANT = 1e-12;

    @Override
    public Class<Double> getType() {
        return Double.class;
    }

    @Override
    public String getName() {
        return "java.lang.Double-Correlation";
    }

    @Override
    public double getDefaultThreshold() {
        return DEFAULT_THRESHOLD;
    }

    @Override
    public double compare(GenericTrajectory<Double> a, GenericTrajectory<Double> b) {
        if (a.isEmpty() || b.isEmpty()) {
            return a.isEmpty() && b.isEmpty() ? 0.0 : 1.0;
        }
        int n = TimeAxis.commonLength(a.size(), b.size());
        Series x = new Series(TimeAxis.resample(a, n));
        Series y = new Series(TimeAxis.resample(b, n));
        return distance(x, y, -1.0);
    }

    /** Largest lag for common length n. */
    static int maxLag(int n) {
        return (int) Math.floor(MAX_LAG_FRACTION * n);
    }

    /**
     * The distance of two series of one length; with {@code threshold >= 0} it may return early
     * with the first lag's distance that is {@code <= threshold} (so "within" is exact), else the
     * minimum over all lags (the exact distance).
     */
    static double distance(Series x, Series y, double threshold) {
        int n = x.v.length;
        if (x.constant || y.constant) {
            return x.constant && y.constant ? 0.0 : 1.0;
        }
        int maxLag = maxLag(n);
        double best = 1.0;
        for (int s = 0; s <= 2 * maxLag; s++) {
            // lags in the order 0, 1, -1, 2, -2, …: the likely best first
            int lag = (s & 1) == 1 ? (s + 1) / 2 : -(s / 2);
            int m = n - Math.abs(lag);
            if (m < 2) {
                continue;
            }
            int xo = Math.max(0, -lag);
            int yo = Math.max(0, lag);
            double sx = x.sum(xo, m);
            double sy = y.sum(yo, m);
            double vx = m * x.sumSq(xo, m) - sx * sx;
            double vy = m * y.sumSq(yo, m) - sy * sy;
            boolean cx = vx <= CONSTANT * m * x.sumSq(xo, m) + Double.MIN_NORMAL;
            boolean cy = vy <= CONSTANT * m * y.sumSq(yo, m) + Double.MIN_NORMAL;
            double r;
            if (cx || cy) {
                r = cx && cy ? 1.0 : 0.0;
            } else {
                double sxy = cross(x.c, xo, y.c, yo, m);
                r = (m * sxy - sx * sy) / Math.sqrt(vx * vy);
            }
            double d = 1.0 - Math.max(0.0, Math.min(1.0, r));
            if (d < best) {
                best = d;
            }
            if (threshold >= 0 && d <= threshold) {
                return d;
            }
        }
        return best;
    }

    private static double cross(double[] x, int xo, double[] y, int yo, int m) {
        double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
        int k = 0;
        for (; k + 4 <= m; k += 4) {
            s0 += x[xo + k] * y[yo + k];
            s1 += x[xo + k + 1] * y[yo + k + 1];
            s2 += x[xo + k + 2] * y[yo + k + 2];
            s3 += x[xo + k + 3] * y[yo + k + 3];
        }
        for (; k < m; k++) {
            s0 += x[xo + k] * y[yo + k];
        }
        return (s0 + s1) + (s2 + s3);
    }

    /** A series centred on its mean, with prefix sums of values and squares. */
    static final class Series {
        final double[] v;
        final double[] c;
        final double[] prefix;
        final double[] prefixSq;
        final boolean constant;

        Series(double[] v) {
            this.v = v;
            int n = v.length;
            double mean = 0;
            double min = Double.POSITIVE_INFINITY;
            double max = Double.NEGATIVE_INFINITY;
            for (double d : v) {
                mean += d;
                min = Math.min(min, d);
                max = Math.max(max, d);
            }
            mean /= Math.max(n, 1);
            constant = n == 0 || min == max;
            c = new double[n];
            prefix = new double[n + 1];
            prefixSq = new double[n + 1];
            for (int i = 0; i < n; i++) {
                c[i] = v[i] - mean;
                prefix[i + 1] = prefix[i] + c[i];
                prefixSq[i + 1] = prefixSq[i] + c[i] * c[i];
            }
        }

        double sum(int from, int m) {
            return prefix[from + m] - prefix[from];
        }

        double sumSq(int from, int m) {
            return prefixSq[from + m] - prefixSq[from];
        }
    }

    @Override
    public DistanceBatch prepare(List<GenericTrajectory<Double>> trajectories) {
        return new CorrelationBatch(trajectories);
    }

    private static final class CorrelationBatch extends NumericBatch {
        private final Series[] series;
        private final java.util.concurrent.ConcurrentHashMap<Long, Series> other = new java.util.concurrent.ConcurrentHashMap<>();

        CorrelationBatch(List<GenericTrajectory<Double>> ts) {
            super(ts);
            series = new Series[ts.size()];
            if (uniformLength()) {
                int n = length();
                for (int i = 0; i < ts.size(); i++) {
                    if (sizeOf(i) > 0) {
                        series[i] = new Series(java.util.Arrays.copyOfRange(matrix, i * n, (i + 1) * n));
                    }
                }
            }
        }

        private Series series(int i, int n) {
            if (uniformLength()) {
                return series[i];
            }
            return other.computeIfAbsent(((long) i << 32) | n, k -> new Series(values(i, n)));
        }

        @Override
        public double distance(int i, int j) {
            return compute(i, j, -1.0);
        }

        @Override
        public boolean within(int i, int j, double threshold) {
            return compute(i, j, Math.max(0.0, threshold)) <= threshold;
        }

        private double compute(int i, int j, double threshold) {
            int ni = sizeOf(i);
            int nj = sizeOf(j);
            if (ni == 0 || nj == 0) {
                return ni == 0 && nj == 0 ? 0.0 : 1.0;
            }
            int n = uniformLength() ? length() : TimeAxis.commonLength(ni, nj);
            return ComparatorDoubleCorrelation.distance(series(i, n), series(j, n), threshold);
        }
    }
}
