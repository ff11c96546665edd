package macs.ofai.learning.comparison;

import macs.ofai.learning.data.internal.ExactProducts;
import macs.ofai.learning.data.internal.TrajectoryArrays;
import macs.ofai.learning.data.GenericTrajectory;

/**
 * Puts trajectories of different length or stamps on one time axis (DESIGN 4): the relative time
 * of the part compared (0 = first stamp, 1 = last), sampled at {@code n} evenly spaced points.
 *
 * <p>Numeric data is linearly interpolated, categorical data takes the nearest sample (the earlier
 * one on a tie). Positions are compared in exact integer arithmetic, so a trajectory with evenly
 * spaced stamps sampled at its own length comes back unchanged, bit for bit. Products of a time
 * offset and a number of points that could overflow a long (stamps spanning more than
 * 2<sup>63</sup> ms divided by the number of points) are compared in 128 bits
 * ({@link ExactProducts}), so no stamp within {@link GenericTrajectory#MAX_STAMP} gives a wrong
 * value.
 */
public final class TimeAxis {
    private TimeAxis() {
    }

    /** The common number of points for two trajectories: the larger of their lengths. */
    public static int commonLength(int na, int nb) {
        return Math.max(na, nb);
    }

    /**
     * Whether the stamps are evenly spaced, so that sampling at the trajectory's own length is the
     * identity.
     */
    public static boolean isUniform(long[] times, int size) {
        if (size < 3) {
            return true;
        }
        long t0 = times[0];
        long span = times[size - 1] - t0;
        long m = size - 1;
        boolean wide = ExactProducts.mayOverflow(span, m);
        for (int i = 1; i < size - 1; i++) {
            if (wide ? ExactProducts.compare(times[i] - t0, m, i, span) != 0 : (times[i] - t0) * m != i * span) {
                return false;
            }
        }
        return true;
    }

    /**
     * The values of a numeric trajectory at {@code n} evenly spaced relative times. A single sample
     * gives a constant; an empty trajectory an empty array.
     */
    public static double[] resample(GenericTrajectory<Double> t, int n) {
        int size = t.size();
        double[] v = TrajectoryArrays.doubles(t);
        if (size == 0) {
            return new double[0];
        }
        double[] out = new double[n];
        if (size == 1 || n == 1) {
            java.util.Arrays.fill(out, v[0]);
            return out;
        }
        long[] times = TrajectoryArrays.times(t);
        if (n == size && isUniform(times, size)) {
            System.arraycopy(v, 0, out, 0, n);
            return out;
        }
        long t0 = times[0];
        long span = times[size - 1] - t0;
        long m = n - 1;
        if (ExactProducts.mayOverflow(span, m)) {
            return resampleWide(times, v, size, n, out);
        }
        int i = 0;
        for (int k = 0; k < n; k++) {
            // target position k/m of the span, compared as (time - t0) * m against k * span
            long target = (long) k * span;
            while (i < size - 2 && (times[i + 1] - t0) * m <= target) {
                i++;
            }
            long at = (times[i] - t0) * m;
            if (at == target) {
                out[k] = v[i];
            } else if ((times[i + 1] - t0) * m == target) {
                out[k] = v[i + 1];
            } else {
                double w = (double) (target - at) / (double) ((times[i + 1] - times[i]) * m);
                out[k] = v[i] + w * (v[i + 1] - v[i]);
            }
        }
        return out;
    }

    /** {@link #resample} where the products of the position arithmetic need 128 bits. */
    private static double[] resampleWide(long[] times, double[] v, int size, int n, double[] out) {
        long t0 = times[0];
        long span = times[size - 1] - t0;
        long m = n - 1;
        int i = 0;
        for (int k = 0; k < n; k++) {
            while (i < size - 2 && ExactProducts.compare(times[i + 1] - t0, m, k, span) <= 0) {
                i++;
            }
            int at = ExactProducts.compare(times[i] - t0, m, k, span);
            if (at == 0) {
                out[k] = v[i];
            } else if (ExactProducts.compare(times[i + 1] - t0, m, k, span) == 0) {
                out[k] = v[i + 1];
            } else {
                double w = ExactProducts.fraction(times[i] - t0, m, k, span, times[i + 1] - times[i], m);
                out[k] = v[i] + w * (v[i + 1] - v[i]);
            }
        }
        return out;
    }

    /**
     * For each of {@code n} evenly spaced relative times, the index of the nearest sample (the
     * earlier on a tie). Empty for an empty trajectory.
     */
    public static int[] nearest(GenericTrajectory<?> t, int n) {
        int size = t.size();
        if (size == 0) {
            return new int[0];
        }
        int[] out = new int[n];
        if (size == 1 || n == 1) {
            return out;
        }
        long[] times = TrajectoryArrays.times(t);
        long t0 = times[0];
        long span = times[size - 1] - t0;
        long m = n - 1;
        boolean wide = ExactProducts.mayOverflow(span, 2 * m);
        int i = 0;
        for (int k = 0; k < n; k++) {
            if (wide) {
                while (i < size - 2 && ExactProducts.compare(times[i + 1] - t0, m, k, span) <= 0) {
                    i++;
                }
                // after < before  ⟺  ((t[i+1] − t0) + (t[i] − t0)) · m < 2k · span
                long both = (times[i + 1] - t0) + (times[i] - t0);
                out[k] = ExactProducts.compare(both, m, 2L * k, span) < 0 ? i + 1 : i;
                continue;
            }
            long target = (long) k * span;
            while (i < size - 2 && (times[i + 1] - t0) * m <= target) {
                i++;
            }
            long before = target - (times[i] - t0) * m;
            long after = (times[i + 1] - t0) * m - target;
            out[k] = after < before ? i + 1 : i;
        }
        return out;
    }
}
