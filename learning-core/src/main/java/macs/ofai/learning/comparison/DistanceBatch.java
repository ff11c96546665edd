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
}
