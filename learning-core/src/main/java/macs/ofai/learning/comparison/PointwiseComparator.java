package macs.ofai.learning.comparison;

import macs.ofai.learning.data.GenericTrajectory;

/**
 * Base of comparators for composite perception data: the mean over the common time axis
 * (nearest-sample alignment) of a per-sample distance in [0, 1].
 *
 * @param <T> the data type
 */
public abstract class PointwiseComparator<T> implements Comparator<T> {

    /** The distance in [0, 1] of two samples. */
    protected abstract double sampleDistance(T a, T b);

    @Override
    public double compare(GenericTrajectory<T> a, GenericTrajectory<T> b) {
        if (a.isEmpty() || b.isEmpty()) {
            return a.isEmpty() && b.isEmpty() ? 0.0 : 1.0;
        }
        int n = TimeAxis.commonLength(a.size(), b.size());
        int[] ia = TimeAxis.nearest(a, n);
        int[] ib = TimeAxis.nearest(b, n);
        double sum = 0;
        for (int k = 0; k < n; k++) {
            sum += sampleDistance(a.getData(ia[k]), b.getData(ib[k]));
        }
        return Math.min(1.0, sum / n);
    }

    /** {@code |a−b| / max(|a|,|b|)}, 0 where both are 0. */
    protected static double relativeDifference(double a, double b) {
        double m = Math.max(Math.abs(a), Math.abs(b));
        return m == 0 ? 0.0 : Math.abs(a - b) / m;
    }

    /** {@code r / (r + scale)}: 0 for r = 0, 1/2 at r = scale, towards 1 for large r. */
    protected static double saturating(double r, double scale) {
        return r / (r + scale);
    }
}
