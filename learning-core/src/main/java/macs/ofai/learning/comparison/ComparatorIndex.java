package macs.ofai.learning.comparison;

import macs.ofai.learning.data.types.Index;

/**
 * Compares trajectories of {@link Index}: the ratio of the number of differing indices to the
 * total number of indices on the common time axis (spec 2.4). Indices are categories: 3 differs
 * from 4 as much as from 400.
 */
public final class ComparatorIndex extends CategoricalComparator<Index> {

    /** Default threshold: trajectories that agree on at least 90 % of the axis are one cluster. */
    public static final double DEFAULT_THRESHOLD = 0.1;

    @Override
    public Class<Index> getType() {
        return Index.class;
    }

    @Override
    public String getName() {
        return Index.class.getCanonicalName();
    }

    @Override
    public double getDefaultThreshold() {
        return DEFAULT_THRESHOLD;
    }
}
