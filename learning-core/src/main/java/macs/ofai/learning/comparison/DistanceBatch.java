package macs.ofai.learning.comparison;

import java.util.Objects;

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
     * A block of the distance matrix: {@code out[off + (i − iFrom)·w + (j − jFrom)] = distance(i, j)}
     * for {@code iFrom ≤ i < iTo}, {@code jFrom ≤ j < jTo}, {@code w = jTo − jFrom} (row-major), the
     * same bits as {@link #distance}. A batch may compute several at once: the Area batch reads
     * each column's series once for four rows, where pair by pair it would stream it from memory
     * four times.
     *
     * @throws IndexOutOfBoundsException if a range or the output range is out of bounds
     */
    default void distances(int iFrom, int iTo, int jFrom, int jTo, double[] out, int off) {
        int w = checkBlock(this, iFrom, iTo, jFrom, jTo, out, off);
        for (int i = iFrom; i < iTo; i++) {
            for (int j = jFrom; j < jTo; j++) {
                out[off + (i - iFrom) * w + (j - jFrom)] = distance(i, j);
            }
        }
    }

    /** Checks the ranges of {@link #distances}; returns the block's width. */
    static int checkBlock(DistanceBatch batch, int iFrom, int iTo, int jFrom, int jTo, double[] out, int off) {
        Objects.checkFromToIndex(iFrom, iTo, batch.size());
        Objects.checkFromToIndex(jFrom, jTo, batch.size());
        int w = jTo - jFrom;
        Objects.checkFromIndexSize(off, Math.multiplyExact(iTo - iFrom, w), out.length);
        return w;
    }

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
