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
     * Optional summaries of groups of trajectories that bound the distance of a trajectory to every
     * member of a group at once. Clustering may then test a trajectory against a whole cluster and
     * skip it, without changing the result. Null where the batch offers none.
     */
    default GroupBounds groupBounds() {
        return null;
    }

    /**
     * Summaries of groups: {@link #mayBeWithin} must answer true whenever some member of the group
     * is within the threshold of trajectory {@code i}.
     */
    interface GroupBounds {
        /** The summary of the group holding trajectory {@code i} alone. */
        Object summary(int i);

        /** The summary of the union of two groups (may reuse {@code into}). */
        Object merge(Object into, Object other);

        /** False only if no member of the group summarised can be within {@code threshold} of {@code i}. */
        boolean mayBeWithin(int i, Object summary, double threshold);
    }
}
