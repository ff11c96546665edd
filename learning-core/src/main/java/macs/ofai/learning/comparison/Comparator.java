package macs.ofai.learning.comparison;

import java.io.Serializable;
import java.util.List;

import macs.ofai.learning.data.GenericTrajectory;

/**
 * A distance measure between two whole trajectories of one data type (spec 2.4), in [0, 1]:
 * 0 = the same, 1 = as different as can be.
 *
 * <p>Trajectories of different length or stamps are first put on one time axis: the relative time
 * of the part compared, resampled to a common number of points (DESIGN 4). Both empty: 0; one
 * empty: 1.
 *
 * <p>Implementations are stateless, thread-safe and Serializable (a Clusterer carries its comparator
 * across RMI). They are found by {@link ComparatorFactory}
 * through {@link java.util.ServiceLoader}: list the class in
 * {@code META-INF/services/macs.ofai.learning.comparison.Comparator}.
 *
 * @param <T> the data type compared
 */
public interface Comparator<T> extends Serializable {

    /** The data type this comparator compares. */
    Class<T> getType();

    /**
     * The display name: the data type's canonical name, with a suffix where a type has more than
     * one comparator ("java.lang.Double-Area"), as in spec figure 3. Unique among comparators.
     */
    String getName();

    /**
     * The threshold of single-linkage clustering that suits this distance (DESIGN 5), used unless
     * a config overrides it.
     */
    double getDefaultThreshold();

    /**
     * The distance of {@code a} and {@code b}, in [0, 1].
     *
     * @throws IllegalArgumentException if a trajectory holds data this comparator cannot compare
     */
    double compare(GenericTrajectory<T> a, GenericTrajectory<T> b);

    /**
     * Prepares many trajectories for all-pairs comparison, doing per-trajectory work (resampling,
     * spectra) once. The batch's distances must equal {@link #compare} exactly.
     */
    default DistanceBatch prepare(List<GenericTrajectory<T>> trajectories) {
        List<GenericTrajectory<T>> ts = List.copyOf(trajectories);
        return new DistanceBatch() {
            @Override
            public int size() {
                return ts.size();
            }

            @Override
            public double distance(int i, int j) {
                return compare(ts.get(i), ts.get(j));
            }
        };
    }
}
