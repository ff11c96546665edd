package macs.ofai.learning.comparison;

/**
 * Trajectories prepared by a {@link Comparator} for comparing many pairs: per-trajectory work done
 * once. Indices are positions in the list given to {@link Comparator#prepare}.
 */
public interface DistanceBatch {

    /** The number of trajectories. */
    int size();

    /** The distance of trajectories {@code i} and {@code j}, equal to the comparator's compare. */
    double distance(int i, int j);

    /**
     * Whether {@code distance(i, j) <= threshold}. Implementations may stop summing as soon as the
     * answer is certain; the answer must be exactly the one {@link #distance} gives.
     */
    default boolean within(int i, int j, double threshold) {
        return distance(i, j) <= threshold;
    }

    /**
     * Optional pruning data: {@code keys[p][i]} and {@code scales[i]} such that
     * {@code within(i, j, t)} implies {@code |keys[p][i] − keys[p][j]| ≤ t·(scales[i] + scales[j])}
     * for every p (e.g. distances to pivots under a metric that bounds the comparator's distance).
     * Clustering may then skip pairs that break it, without changing the result. Null where the
     * batch offers none.
     */
    default Pruning pruning() {
        return null;
    }

    /**
     * See {@link #pruning()}.
     *
     * @param keys   per pivot, per trajectory
     * @param scales per trajectory, &ge; 0
     */
    record Pruning(double[][] keys, double[] scales) { }
}
