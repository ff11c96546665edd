package macs.ofai.learning.comparison;

import java.util.List;
import java.util.Objects;

import macs.ofai.learning.data.GenericTrajectory;

/**
 * Base of comparators for categorical data (Index, Action): the fraction of the positions of the
 * common time axis at which the two trajectories differ (nearest-sample alignment, DESIGN 4).
 *
 * @param <T> the data type, compared with {@link Object#equals}
 */
public abstract class CategoricalComparator<T> implements Comparator<T> {

    @Override
    public double compare(GenericTrajectory<T> a, GenericTrajectory<T> b) {
        if (a.isEmpty() || b.isEmpty()) {
            return a.isEmpty() && b.isEmpty() ? 0.0 : 1.0;
        }
        int n = TimeAxis.commonLength(a.size(), b.size());
        int[] ia = TimeAxis.nearest(a, n);
        int[] ib = TimeAxis.nearest(b, n);
        int differing = 0;
        for (int k = 0; k < n; k++) {
            if (!Objects.equals(a.getData(ia[k]), b.getData(ib[k]))) {
                differing++;
            }
        }
        return (double) differing / n;
    }

    @Override
    public DistanceBatch prepare(List<GenericTrajectory<T>> trajectories) {
        return Comparator.super.prepare(trajectories);
    }
}
