package macs.ofai.learning.characterisation;

import java.util.List;

import macs.ofai.learning.data.internal.ExactProducts;
import macs.ofai.learning.data.internal.TrajectoryArrays;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.types.ColorBlob;
import macs.ofai.learning.data.types.Point2dFeature;

/**
 * Puts a trajectory (usually one part of it) on the relative time axis of a prototype: {@code m}
 * evenly spaced points on [0, 1], 0 being its first stamp and 1 its last (DESIGN 4).
 *
 * <p>Numeric data is linearly interpolated between the two samples around each point. A data type
 * is numeric when it has fixed numeric components: every {@link Number} (one component,
 * "value"), {@link ColorBlob} ("x", "y", "size", "red", "green", "blue") and
 * {@link Point2dFeature} ("x", "y", "scale", "cos orientation", "sin orientation": the angle
 * as a unit vector, so that averaging and interpolation do not break at ±π). Every other type
 * ({@link macs.ofai.learning.data.types.Index}, {@link macs.ofai.learning.data.types.Action},
 * String, Boolean, types added later) is categorical: each point takes the value of the nearest
 * sample (the earlier one on a tie), in its string form (spec 2.2.1), which round-trips.
 *
 * <p>A single sample gives a constant. Positions are compared in integer arithmetic, so a point
 * that falls on a stamp takes that sample's value exactly; in 128 bits where the products of a
 * wide span of stamps and the number of points would overflow a long ({@link ExactProducts}).
 */
public final class RelativeTimeResampler {
    /** The largest number of points a prototype or network input may have. */
    public static final int MAX_POINTS = 10_000;

    private static final List<String> SCALAR = List.of("value");
    private static final List<String> COLOR_BLOB = List.of("x", "y", "size", "red", "green", "blue");
    private static final List<String> POINT_2D = List.of("x", "y", "scale", "cos orientation", "sin orientation");

    private RelativeTimeResampler() {
    }

    /** Whether values of {@code type} are resampled by interpolation (see the class comment). */
    public static boolean isNumeric(Class<?> type) {
        return Number.class.isAssignableFrom(type) || type == ColorBlob.class || type == Point2dFeature.class;
    }

    /**
     * The names of the numeric components of {@code type}.
     *
     * @throws IllegalArgumentException if the type is categorical
     */
    public static List<String> components(Class<?> type) {
        if (Number.class.isAssignableFrom(type)) {
            return SCALAR;
        }
        if (type == ColorBlob.class) {
            return COLOR_BLOB;
        }
        if (type == Point2dFeature.class) {
            return POINT_2D;
        }
        throw new IllegalArgumentException(type.getName() + " is categorical, it has no numeric components");
    }

    /** The {@code m} relative positions k/(m−1), k = 0 … m−1. */
    public static double[] axis(int m) {
        checkPoints(m);
        double[] u = new double[m];
        for (int k = 0; k < m; k++) {
            u[k] = (double) k / (m - 1);
        }
        return u;
    }

    static void checkPoints(int m) {
        if (m < 2 || m > MAX_POINTS) {
            throw new IllegalArgumentException("number of points " + m + " outside 2.." + MAX_POINTS);
        }
    }

    /**
     * The numeric components of {@code t} at {@code m} relative times, indexed [component][point].
     *
     * @throws EventCharacterisationException if {@code t} is empty, categorical or holds a value
     *                                        that is not finite
     */
    public static double[][] resampleNumeric(GenericTrajectory<?> t, int m) {
        checkPoints(m);
        int size = t.size();
        if (size == 0) {
            throw new EventCharacterisationException("trajectory '" + t.getID() + "' has no samples to resample");
        }
        if (!isNumeric(t.getType())) {
            throw new EventCharacterisationException("trajectory '" + t.getID() + "' holds "
                    + t.getType().getName() + ", which is not numeric");
        }
        int c = components(t.getType()).size();
        double[][] v;
        if (t.isNumeric()) { // Double: the primitive array itself, no boxing
            v = new double[][] {TrajectoryArrays.doubles(t)};
            for (int i = 0; i < size; i++) {
                finite(v[0][i], t, i);
            }
        } else {
            v = new double[c][size];
            for (int i = 0; i < size; i++) {
                fill(v, i, t.getData(i), t);
            }
        }
        double[][] out = new double[c][m];
        long[] times = TrajectoryArrays.times(t);
        for (int k = 0; k < m; k++) {
            Segment s = locate(times, size, k, m);
            for (int j = 0; j < c; j++) {
                out[j][k] = s.weight == 0.0 ? v[j][s.index] : v[j][s.index] + s.weight * (v[j][s.index + 1] - v[j][s.index]);
            }
        }
        return out;
    }

    /**
     * The values of {@code t} (any type) at {@code m} relative times, each the string form of the
     * nearest sample (the earlier one on a tie).
     *
     * @throws EventCharacterisationException if {@code t} is empty
     */
    public static String[] resampleCategorical(GenericTrajectory<?> t, int m) {
        checkPoints(m);
        int size = t.size();
        if (size == 0) {
            throw new EventCharacterisationException("trajectory '" + t.getID() + "' has no samples to resample");
        }
        String[] out = new String[m];
        long[] times = TrajectoryArrays.times(t);
        for (int k = 0; k < m; k++) {
            Segment s = locate(times, size, k, m);
            int i = s.index;
            if (s.weight > 0.5) {
                i++;
            }
            out[k] = String.valueOf(t.getData(i));
        }
        return out;
    }

    /** The sample at or before point k, and the fraction of the way to the next one. */
    private record Segment(int index, double weight) {
    }

    private static Segment locate(long[] times, int size, int k, int m) {
        if (size == 1) {
            return new Segment(0, 0.0);
        }
        long t0 = times[0];
        long span = times[size - 1] - t0;
        long steps = m - 1;
        if (ExactProducts.mayOverflow(span, steps)) {
            return locateWide(times, size, k, steps);
        }
        long target = k * span; // point k lies at (time - t0) * steps == k * span
        int lo = 0;
        int hi = size - 1;
        while (hi - lo > 1) { // largest i with (times[i] - t0) * steps <= target
            int mid = (lo + hi) >>> 1;
            if ((times[mid] - t0) * steps <= target) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        long at = (times[lo] - t0) * steps;
        if (at == target) {
            return new Segment(lo, 0.0);
        }
        if (lo == size - 1) {
            return new Segment(lo, 0.0);
        }
        double w = (double) (target - at) / (double) ((times[lo + 1] - times[lo]) * steps);
        return w >= 1.0 ? new Segment(lo + 1, 0.0) : new Segment(lo, w);
    }

    /** {@link #locate} where the products need 128 bits (stamps spanning more than 2^63 / steps ms). */
    private static Segment locateWide(long[] times, int size, int k, long steps) {
        long t0 = times[0];
        long span = times[size - 1] - t0;
        int lo = 0;
        int hi = size - 1;
        while (hi - lo > 1) {
            int mid = (lo + hi) >>> 1;
            if (ExactProducts.compare(times[mid] - t0, steps, k, span) <= 0) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        if (ExactProducts.compare(times[lo] - t0, steps, k, span) == 0 || lo == size - 1) {
            return new Segment(lo, 0.0);
        }
        double w = ExactProducts.fraction(times[lo] - t0, steps, k, span, times[lo + 1] - times[lo], steps);
        return w >= 1.0 ? new Segment(lo + 1, 0.0) : new Segment(lo, w);
    }

    private static void fill(double[][] v, int i, Object datum, GenericTrajectory<?> t) {
        switch (datum) {
            case Number n -> v[0][i] = finite(n.doubleValue(), t, i);
            case ColorBlob b -> {
                v[0][i] = b.x();
                v[1][i] = b.y();
                v[2][i] = b.size();
                v[3][i] = b.red();
                v[4][i] = b.green();
                v[5][i] = b.blue();
            }
            case Point2dFeature p -> {
                v[0][i] = p.x();
                v[1][i] = p.y();
                v[2][i] = p.scale();
                v[3][i] = Math.cos(p.orientation());
                v[4][i] = Math.sin(p.orientation());
            }
            default -> throw new EventCharacterisationException("trajectory '" + t.getID() + "': "
                    + datum.getClass().getName() + " is not numeric");
        }
    }

    private static double finite(double d, GenericTrajectory<?> t, int i) {
        if (!Double.isFinite(d)) {
            throw new EventCharacterisationException("trajectory '" + t.getID() + "': value " + d
                    + " at time " + t.getTime(i) + " is not finite");
        }
        return d;
    }
}
