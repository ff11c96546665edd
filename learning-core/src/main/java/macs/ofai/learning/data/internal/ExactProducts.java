package macs.ofai.learning.data.internal;

/**
 * Exact comparisons of products of two non-negative longs, for the relative-time arithmetic of
 * resampling: the position of a stamp on an axis of {@code m} steps is compared as
 * {@code (time - t0) · m} against {@code k · span}, products that overflow a long once the span
 * of the stamps times the number of points passes 2<sup>63</sup> (about 2.3·10<sup>18</sup> ms
 * at 5 points). Computed here in 128 bits, so no stamp within
 * {@link macs.ofai.learning.data.GenericTrajectory#MAX_STAMP} can give a wrong position.
 */
public final class ExactProducts {
    private ExactProducts() {
    }

    /** Whether {@code a · b} may overflow a long for some {@code a ≤ maxA}, {@code b ≤ maxB} (all ≥ 0). */
    public static boolean mayOverflow(long maxA, long maxB) {
        return maxA != 0 && maxB > Long.MAX_VALUE / maxA;
    }

    /** The sign of {@code a·b − c·d}, exactly (all four ≥ 0). */
    public static int compare(long a, long b, long c, long d) {
        long hi1 = Math.multiplyHigh(a, b);
        long hi2 = Math.multiplyHigh(c, d);
        if (hi1 != hi2) {
            return Long.compare(hi1, hi2);
        }
        return Long.compareUnsigned(a * b, c * d);
    }

    /**
     * {@code (c·d − a·b) / (e·f)} in double precision from the exact 128-bit products, where
     * {@code a·b ≤ c·d} (all six ≥ 0, {@code e·f > 0}): the fraction of the way from one
     * stamp to the next at which a point lies.
     */
    public static double fraction(long a, long b, long c, long d, long e, long f) {
        long hi = Math.multiplyHigh(c, d) - Math.multiplyHigh(a, b);
        long lo1 = a * b;
        long lo2 = c * d;
        long lo = lo2 - lo1;
        if (Long.compareUnsigned(lo2, lo1) < 0) {
            hi--;
        }
        return toDouble(hi, lo) / toDouble(Math.multiplyHigh(e, f), e * f);
    }

    private static double toDouble(long hi, long lo) {
        double low = (double) (lo >>> 1) * 2.0 + (lo & 1L);
        return hi * 0x1p64 + low;
    }
}
