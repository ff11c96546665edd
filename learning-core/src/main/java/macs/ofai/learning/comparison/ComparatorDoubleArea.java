package macs.ofai.learning.comparison;

import java.util.List;

import macs.ofai.learning.data.GenericTrajectory;

/**
 * Compares trajectories of {@link Double} by area (spec 2.4): the area between the two
 * trajectories relative to the discrete integral of the maximum of their absolute values,
 * {@code d = Σ|a−b| / Σ max(|a|,|b|)} over the common time axis (DESIGN 4), 0 where both are all
 * zero, and capped at 1 (trajectories of opposite sign can exceed it).
 *
 * <p>Scale matters: 2·s and s are at distance 0.5. O(n) a pair. The batch form resamples each
 * trajectory once and stops summing as soon as {@code Σ|a−b|} exceeds {@code t·(Σ|a|+Σ|b|)}, which
 * proves {@code d > t} (the denominator is at most {@code Σ|a|+Σ|b|}, partial sums only grow).
 */
public final class ComparatorDoubleArea implements Comparator<Double> {

    /**
     * Default threshold: 0.15, chosen on noisy synthetic behaviours (see ComparatorThresholdsTest):
     * sensor noise of a few per cent stays well below it, a change of amplitude by a third does not.
     */
    public static final double DEFAULT_THRESHOLD = 0.15;

    @Override
    public Class<Double> getType() {
        return Double.class;
    }

    @Override
    public String getName() {
        return "java.lang.Double-Area";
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
        double[] x = TimeAxis.resample(a, n);
        double[] y = TimeAxis.resample(b, n);
        return area(x, 0, y, 0, n, Double.POSITIVE_INFINITY);
    }

    /**
     * The area distance of {@code x[xo..xo+n)} and {@code y[yo..yo+n)}; {@link Double#POSITIVE_INFINITY}
     * as soon as the partial sum of |x−y| exceeds {@code exitAt}. The summation order does not
     * depend on {@code exitAt}, so a result that is returned is the exact distance.
     */
    static double area(double[] x, int xo, double[] y, int yo, int n, double exitAt) {
        // one accumulator each, in blocks: the simple loop is the one the JIT compiles best
        double l1 = 0;
        double max = 0;
        int k = 0;
        while (k < n) {
            int end = Math.min(n, k + 64);
            for (; k < end; k++) {
                double a = x[xo + k];
                double b = y[yo + k];
                l1 += Math.abs(a - b);
                max += Math.max(Math.abs(a), Math.abs(b));
            }
            if (l1 > exitAt) {
                return Double.POSITIVE_INFINITY;
            }
        }
        if (max == 0.0) {
            return 0.0;
        }
        return Math.min(1.0, l1 / max);
    }

    @Override
    public DistanceBatch prepare(List<GenericTrajectory<Double>> trajectories) {
        return new AreaBatch(trajectories);
    }

    private static final class AreaBatch extends NumericBatch {
        private final double[] absSums;

        AreaBatch(List<GenericTrajectory<Double>> ts) {
            super(ts);
            absSums = new double[ts.size()];
            if (uniformLength()) {
                int n = length();
                for (int i = 0; i < ts.size(); i++) {
                    double s = 0;
                    for (int k = 0; k < n && sizeOf(i) > 0; k++) {
                        s += Math.abs(matrix[i * n + k]);
                    }
                    absSums[i] = s;
                }
            }
        }

        @Override
        public double distance(int i, int j) {
            return compute(i, j, Double.POSITIVE_INFINITY);
        }

        /**
         * L1 distances to a few pivots (farthest-first). L1 is a metric, so
         * {@code |L1(i,p) − L1(j,p)| ≤ L1(i,j)}, and {@code d ≤ t} needs
         * {@code L1(i,j) ≤ t·Σmax ≤ t·(Σ|a|+Σ|b|)}.
         */
        @Override
        public Pruning pruning() {
            int count = size();
            if (!uniformLength() || count < 64) {
                return null;
            }
            for (int i = 0; i < count; i++) {
                if (sizeOf(i) == 0) {
                    return null;
                }
            }
            int n = length();
            int pivots = 4;
            double[][] keys = new double[pivots][count];
            double[] nearest = new double[count];
            java.util.Arrays.fill(nearest, Double.POSITIVE_INFINITY);
            int pivot = 0;
            for (int p = 0; p < pivots; p++) {
                int far = 0;
                for (int i = 0; i < count; i++) {
                    double l1 = 0;
                    int a = i * n;
                    int b = pivot * n;
                    for (int k = 0; k < n; k++) {
                        l1 += Math.abs(matrix[a + k] - matrix[b + k]);
                    }
                    keys[p][i] = l1;
                    nearest[i] = Math.min(nearest[i], l1);
                    if (nearest[i] > nearest[far]) {
                        far = i;
                    }
                }
                pivot = far;
            }
            return new Pruning(keys, absSums.clone());
        }

        @Override
        public boolean within(int i, int j, double threshold) {
            if (threshold >= 1.0) {
                return true;
            }
            double exitAt = Double.POSITIVE_INFINITY;
            if (uniformLength()) {
                // d >= L1 / (Σ|a| + Σ|b|): once L1 passes t·(Σ|a| + Σ|b|), d > t. The margin keeps
                // rounding of the two sums from ever deciding a case that is not certain.
                exitAt = threshold * (absSums[i] + absSums[j]) * (1 + 1e-9) + Double.MIN_NORMAL;
            }
            return compute(i, j, exitAt) <= threshold;
        }

        private double compute(int i, int j, double exitAt) {
            int ni = sizeOf(i);
            int nj = sizeOf(j);
            if (ni == 0 || nj == 0) {
                return ni == 0 && nj == 0 ? 0.0 : 1.0;
            }
            if (uniformLength()) {
                int n = length();
                return area(matrix, i * n, matrix, j * n, n, exitAt);
            }
            int n = TimeAxis.commonLength(ni, nj);
            return area(values(i, n), 0, values(j, n), 0, n, exitAt);
        }
    }
}
