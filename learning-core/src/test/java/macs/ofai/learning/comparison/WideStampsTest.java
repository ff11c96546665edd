package macs.ofai.learning.comparison;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.math.BigDecimal;
import java.math.BigInteger;
import java.math.MathContext;
import java.util.Arrays;
import java.util.Random;

import org.junit.jupiter.api.Test;

import macs.ofai.learning.characterisation.RelativeTimeResampler;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.TrajectoryDataException;

/**
 * Resampling gives the right values for every stamp in range (issue 10: stamps beyond about
 * ±2.3·10^18 ms overflowed, data 1..5 resampled to [3.0, 7.27, 4.0, 0.73, 5.0]); stamps beyond the
 * range are refused.
 */
class WideStampsTest {
    private static final long M = GenericTrajectory.MAX_STAMP;

    @Test
    void theIssuesStampsAreRefused() {
        long s = 2_300_000_000_000_000_000L;
        assertThrows(TrajectoryDataException.class, () -> GenericTrajectory.ofDoubles("c",
                new long[] {-s, -s / 2, 0, s / 2, s}, new double[] {1, 2, 3, 4, 5}));
    }

    @Test
    void theWidestSpanResamplesExactly() {
        GenericTrajectory<Double> t = GenericTrajectory.ofDoubles("c", new long[] {-M, -M / 2, 0, M / 2, M},
                new double[] {1, 2, 3, 4, 5});
        assertArrayEquals(new double[] {1, 2, 3, 4, 5}, TimeAxis.resample(t, 5));
        for (int n : new int[] {9, 1001, 4097, 65537}) {
            double[] v = TimeAxis.resample(t, n);
            for (int k = 0; k < n; k++) {
                assertEquals(1 + 4.0 * k / (n - 1), v[k], 1e-12, "point " + k + " of " + n);
            }
            int[] nearest = TimeAxis.nearest(t, n);
            for (int k = 0; k < n; k++) {
                double pos = 4.0 * k / (n - 1);
                int expected = pos - Math.floor(pos) > 0.5 ? (int) Math.ceil(pos) : (int) Math.floor(pos);
                assertEquals(expected, nearest[k], "nearest of point " + k + " of " + n);
            }
        }
        double[][] r = RelativeTimeResampler.resampleNumeric(t, RelativeTimeResampler.MAX_POINTS);
        for (int k = 0; k < RelativeTimeResampler.MAX_POINTS; k++) {
            assertEquals(1 + 4.0 * k / (RelativeTimeResampler.MAX_POINTS - 1), r[0][k], 1e-12, "point " + k);
        }
        assertEquals(Arrays.asList("1.0", "3.0", "5.0"), Arrays.asList(RelativeTimeResampler.resampleCategorical(t, 3)));
    }

    @Test
    void randomWideStampsAgreeWithExactArithmetic() {
        Random r = new Random(10);
        for (int trial = 0; trial < 200; trial++) {
            int size = 2 + r.nextInt(30);
            long[] times = new long[size];
            for (int i = 0; i < size; i++) {
                times[i] = -M + (long) (r.nextDouble() * 2 * M);
            }
            Arrays.sort(times);
            for (int i = 1; i < size; i++) {
                if (times[i] <= times[i - 1]) {
                    times[i] = times[i - 1] + 1;
                }
            }
            double[] values = r.doubles(size, -10, 10).toArray();
            GenericTrajectory<Double> t = GenericTrajectory.ofDoubles("c", times, values);
            int n = 2 + r.nextInt(3000);
            double[] got = TimeAxis.resample(t, n);
            double[] expected = reference(times, values, n);
            for (int k = 0; k < n; k++) {
                assertEquals(expected[k], got[k], 1e-9, "trial " + trial + " point " + k + " of " + n);
            }
        }
    }

    /** Linear interpolation at k/(n−1) of the span, in exact decimal arithmetic. */
    private static double[] reference(long[] times, double[] v, int n) {
        BigInteger t0 = BigInteger.valueOf(times[0]);
        BigInteger span = BigInteger.valueOf(times[times.length - 1]).subtract(t0);
        double[] out = new double[n];
        int i = 0;
        for (int k = 0; k < n; k++) {
            BigInteger target = span.multiply(BigInteger.valueOf(k)); // position × (n − 1)
            while (i < times.length - 2
                    && BigInteger.valueOf(times[i + 1]).subtract(t0).multiply(BigInteger.valueOf(n - 1)).compareTo(target) <= 0) {
                i++;
            }
            BigInteger at = BigInteger.valueOf(times[i]).subtract(t0).multiply(BigInteger.valueOf(n - 1));
            BigInteger width = BigInteger.valueOf(times[i + 1] - times[i]).multiply(BigInteger.valueOf(n - 1));
            BigDecimal w = new BigDecimal(target.subtract(at)).divide(new BigDecimal(width), MathContext.DECIMAL64);
            out[k] = v[i] + w.doubleValue() * (v[i + 1] - v[i]);
        }
        return out;
    }
}
