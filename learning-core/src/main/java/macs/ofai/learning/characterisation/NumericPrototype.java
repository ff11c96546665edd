package macs.ofai.learning.characterisation;

import java.io.Serial;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;

import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;

/**
 * The prototype of a numeric channel (spec 4.2): at each of {@link #points()} evenly spaced
 * relative times of the part, the mean of the members' resampled values and their spread, the
 * population standard deviation sqrt(Σ(x − mean)² / n) (so one member has spread 0, not NaN).
 * Types with several components ({@link RelativeTimeResampler#components}) have a mean and spread
 * per component.
 *
 * <p>{@link #distance} is the root mean square, over every point and component, of the new
 * trajectory's deviation from the mean in units of the spread: sqrt(Σ((x − mean)/s)² / (points ·
 * components)), so that 1 means "one standard deviation off on average". Where the spread is
 * zero or tiny, s is a floor instead: 10⁻³ times the component's mean spread over the points, or,
 * where every spread is 0, 10⁻³ times its largest |mean| (10⁻³ where that is 0 too). The floor
 * keeps a prototype of identical members from giving infinite distances; deviations from it are
 * then large, as they should be (and capped at {@link Double#MAX_VALUE}).
 *
 * <p>Deserialisation goes through the canonical constructor (it is a record), so a stream is
 * checked as strictly as a caller.
 *
 * @param partition  the partition
 * @param channel    the trajectory ID
 * @param part       PRE or POST
 * @param dataType   the canonical name of the data type
 * @param components the names of the numeric components
 * @param mean       the means, [component][point]
 * @param spread     the standard deviations, [component][point], each &ge; 0
 * @param n          the number of members, &ge; 1
 */
public record NumericPrototype(int partition, String channel, Part part, String dataType, List<String> components,
        double[][] mean, double[][] spread, int n) implements TrajectoryPrototype {
    @Serial
    private static final long serialVersionUID = 1L;

    /** @throws IllegalArgumentException if the shapes disagree, or a value is negative or not finite */
    public NumericPrototype {
        Objects.requireNonNull(channel, "channel");
        Objects.requireNonNull(part, "part");
        Objects.requireNonNull(dataType, "dataType");
        components = List.copyOf(components);
        mean = deepCopy(mean);
        spread = deepCopy(spread);
        check(partition, components, mean, spread, n, channel);
    }

    private static void check(int partition, List<String> components, double[][] mean, double[][] spread, int n, String channel) {
        String what = "prototype of '" + channel + "'";
        if (partition < 0) {
            throw new IllegalArgumentException(what + ": partition " + partition + " < 0");
        }
        if (n < 1) {
            throw new IllegalArgumentException(what + ": n = " + n + ", at least one member needed");
        }
        if (components.isEmpty() || mean.length != components.size() || spread.length != components.size()) {
            throw new IllegalArgumentException(what + ": " + components.size() + " components but "
                    + mean.length + " mean and " + spread.length + " spread rows");
        }
        int m = mean[0].length;
        RelativeTimeResampler.checkPoints(m);
        for (int c = 0; c < mean.length; c++) {
            if (mean[c].length != m || spread[c].length != m) {
                throw new IllegalArgumentException(what + ": component '" + components.get(c)
                        + "' does not have " + m + " points");
            }
            for (int k = 0; k < m; k++) {
                if (!Double.isFinite(mean[c][k]) || !Double.isFinite(spread[c][k]) || spread[c][k] < 0) {
                    throw new IllegalArgumentException(what + ": component '" + components.get(c) + "' point " + k
                            + ": mean " + mean[c][k] + ", spread " + spread[c][k]);
                }
            }
        }
    }

    private static double[][] deepCopy(double[][] a) {
        double[][] c = new double[a.length][];
        for (int i = 0; i < a.length; i++) {
            c[i] = a[i].clone();
        }
        return c;
    }

    @Override
    public int points() {
        return mean[0].length;
    }

    /** The means, [component][point] (a copy). */
    @Override
    public double[][] mean() {
        return deepCopy(mean);
    }

    /** The spreads, [component][point] (a copy). */
    @Override
    public double[][] spread() {
        return deepCopy(spread);
    }

    /** The means of component {@code c} at each point (a copy). */
    public double[] mean(int c) {
        return mean[Objects.checkIndex(c, mean.length)].clone();
    }

    /** The spreads of component {@code c} at each point (a copy). */
    public double[] spread(int c) {
        return spread[Objects.checkIndex(c, spread.length)].clone();
    }

    /** The means at each point of the one component of a scalar type (Double, Integer, …). */
    public double[] values() {
        return mean(scalar());
    }

    /** The spreads at each point of the one component of a scalar type. */
    public double[] spreads() {
        return spread(scalar());
    }

    private int scalar() {
        if (components.size() != 1) {
            throw new IllegalStateException("prototype of '" + channel + "' has components " + components
                    + "; ask for one by index");
        }
        return 0;
    }

    /** See the class comment: RMS deviation in units of the (floored) spread. */
    @Override
    public double distance(GenericTrajectory<?> trajectory) {
        double[][] x = RelativeTimeResampler.resampleNumeric(checkedPart(trajectory), points());
        double sum = 0.0;
        for (int c = 0; c < mean.length; c++) {
            double floor = floor(c);
            for (int k = 0; k < mean[c].length; k++) {
                double z = (x[c][k] - mean[c][k]) / Math.max(spread[c][k], floor);
                sum += z * z;
            }
        }
        double d = Math.sqrt(sum / (mean.length * (double) points()));
        return Double.isFinite(d) ? d : Double.MAX_VALUE;
    }

    private double floor(int c) {
        double meanSpread = 0.0;
        double maxAbs = 0.0;
        for (int k = 0; k < spread[c].length; k++) {
            meanSpread += spread[c][k];
            maxAbs = Math.max(maxAbs, Math.abs(mean[c][k]));
        }
        meanSpread /= spread[c].length;
        if (meanSpread > 0) {
            return 1e-3 * meanSpread;
        }
        return maxAbs > 0 ? 1e-3 * maxAbs : 1e-3;
    }

    @Override
    public boolean equals(Object o) {
        return this == o || o instanceof NumericPrototype p && partition == p.partition && n == p.n
                && channel.equals(p.channel) && part == p.part && dataType.equals(p.dataType)
                && components.equals(p.components) && Arrays.deepEquals(mean, p.mean)
                && Arrays.deepEquals(spread, p.spread);
    }

    @Override
    public int hashCode() {
        return Objects.hash(partition, channel, part, n) * 31 + Arrays.deepHashCode(mean);
    }

    @Override
    public String toString() {
        return "NumericPrototype[partition " + partition + ", '" + channel + "', " + part + ", " + dataType + " "
                + components + ", " + points() + " points, n = " + n + "]";
    }
}
