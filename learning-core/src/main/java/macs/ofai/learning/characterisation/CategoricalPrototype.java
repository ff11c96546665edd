package macs.ofai.learning.characterisation;

import java.io.Serial;
import java.util.Arrays;
import java.util.Objects;

import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;

/**
 * The prototype of a categorical channel ({@link macs.ofai.learning.data.types.Index},
 * {@link macs.ofai.learning.data.types.Action}, String, Boolean, …; spec 4.2): at each of
 * {@link #points()} evenly spaced relative times of the part, the mode of the members' values
 * (each member's value there is its nearest sample, see {@link RelativeTimeResampler}), in string
 * form, and the frequency of the mode, the fraction in (0, 1] of members that have it. A tie goes
 * to the value whose string form sorts first.
 *
 * <p>{@link #distance} is the fraction of points at which the new trajectory's value differs from
 * the mode, in [0, 1].
 *
 * @param partition the partition
 * @param channel   the trajectory ID
 * @param part      PRE or POST
 * @param dataType  the canonical name of the data type
 * @param mode      the mode at each point, in string form
 * @param frequency the fraction of members holding the mode at each point, in (0, 1]
 * @param n         the number of members, &ge; 1
 */
public record CategoricalPrototype(int partition, String channel, Part part, String dataType, String[] mode,
        double[] frequency, int n) implements TrajectoryPrototype {
    @Serial
    private static final long serialVersionUID = 1L;

    /** @throws IllegalArgumentException if the lengths disagree or a frequency is outside (0, 1] */
    public CategoricalPrototype {
        Objects.requireNonNull(channel, "channel");
        Objects.requireNonNull(part, "part");
        Objects.requireNonNull(dataType, "dataType");
        mode = mode.clone();
        frequency = frequency.clone();
        String what = "prototype of '" + channel + "'";
        if (partition < 0) {
            throw new IllegalArgumentException(what + ": partition " + partition + " < 0");
        }
        if (n < 1) {
            throw new IllegalArgumentException(what + ": n = " + n + ", at least one member needed");
        }
        RelativeTimeResampler.checkPoints(mode.length);
        if (frequency.length != mode.length) {
            throw new IllegalArgumentException(what + ": " + mode.length + " modes but " + frequency.length
                    + " frequencies");
        }
        for (int k = 0; k < mode.length; k++) {
            Objects.requireNonNull(mode[k], "mode");
            if (!(frequency[k] > 0 && frequency[k] <= 1)) {
                throw new IllegalArgumentException(what + ": frequency " + frequency[k] + " at point " + k
                        + " outside (0, 1]");
            }
        }
    }

    @Override
    public int points() {
        return mode.length;
    }

    /** The modes (a copy). */
    @Override
    public String[] mode() {
        return mode.clone();
    }

    /** The frequencies of the modes (a copy). */
    @Override
    public double[] frequency() {
        return frequency.clone();
    }

    /** The fraction of points where the new trajectory's value is not the mode. */
    @Override
    public double distance(GenericTrajectory<?> trajectory) {
        String[] x = RelativeTimeResampler.resampleCategorical(checkedPart(trajectory), points());
        int differing = 0;
        for (int k = 0; k < x.length; k++) {
            if (!x[k].equals(mode[k])) {
                differing++;
            }
        }
        return (double) differing / x.length;
    }

    @Override
    public boolean equals(Object o) {
        return this == o || o instanceof CategoricalPrototype p && partition == p.partition && n == p.n
                && channel.equals(p.channel) && part == p.part && dataType.equals(p.dataType)
                && Arrays.equals(mode, p.mode) && Arrays.equals(frequency, p.frequency);
    }

    @Override
    public int hashCode() {
        return Objects.hash(partition, channel, part, n) * 31 + Arrays.hashCode(mode);
    }

    @Override
    public String toString() {
        return "CategoricalPrototype[partition " + partition + ", '" + channel + "', " + part + ", " + dataType
                + ", " + points() + " points, n = " + n + "]";
    }
}
