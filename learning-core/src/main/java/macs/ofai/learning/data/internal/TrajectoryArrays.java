package macs.ofai.learning.data.internal;

import macs.ofai.learning.data.GenericTrajectory;

/**
 * The backing arrays of a {@link GenericTrajectory}, not copied, for the comparators, the
 * resampler and the writer on the hot path. Not part of the API: this package is not exported
 * by the module, and callers must neither modify the arrays nor read past
 * {@link GenericTrajectory#size()}.
 */
public final class TrajectoryArrays {

    /** What {@link GenericTrajectory} hands over, once, when its class is initialised. */
    public interface Access {
        /** The values array of a numeric trajectory. */
        double[] doubles(GenericTrajectory<?> t);

        /** The time stamps array. */
        long[] times(GenericTrajectory<?> t);
    }

    private static volatile Access access;

    private TrajectoryArrays() {
    }

    /**
     * Called by GenericTrajectory's static initialiser.
     *
     * @throws IllegalStateException if an access was installed before
     */
    public static synchronized void install(Access a) {
        if (access != null) {
            throw new IllegalStateException("TrajectoryArrays access installed twice");
        }
        access = a;
    }

    /**
     * Returns the backing array of the values of {@code t} (valid up to {@code t.size()}).
     *
     * @throws IllegalStateException if {@code t} is not numeric
     */
    public static double[] doubles(GenericTrajectory<?> t) {
        return access.doubles(t);
    }

    /** Returns the backing array of the time stamps of {@code t} (valid up to {@code t.size()}). */
    public static long[] times(GenericTrajectory<?> t) {
        return access.times(t);
    }
}
