package macs.ofai.learning.comparison;

import macs.ofai.learning.data.types.Action;

/**
 * Compares trajectories of {@link Action}: the ratio of the number of differing action entries to
 * the total number of entries on the common time axis (spec 2.4).
 */
public final class ComparatorAction extends CategoricalComparator<Action> {

    /** Default threshold: trajectories that agree on at least 90 % of the axis are one cluster. */
    public static final double DEFAULT_THRESHOLD = 0.1;

    @Override
    public Class<Action> getType() {
        return Action.class;
    }

    @Override
    public String getName() {
        return Action.class.getCanonicalName();
    }

    @Override
    public double getDefaultThreshold() {
        return DEFAULT_THRESHOLD;
    }
}
