package macs.ofai.learning.data;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.math.BigDecimal;
import java.util.Random;

import org.junit.jupiter.api.Test;

/**
 * The fast number parsing gives the JDK's double, bit for bit, on millions of awkward inputs,
 * except that a literal the JDK reads as infinite (it overflows a double) is refused.
 */
class PlainNumbersTest {

    private static void same(String s) {
        double expected = Double.parseDouble(s);
        double got = PlainNumbers.parseDouble(s);
        if (Double.isInfinite(expected)) {
            assertTrue(Double.isNaN(got), () -> s + " overflows a double and must be refused, got " + got);
            return;
        }
        assertEquals(Double.doubleToRawLongBits(expected), Double.doubleToRawLongBits(got),
                () -> s + ": expected " + expected + " got " + got);
    }

    @Test
    void shortestFormsOfRandomDoubles() {
        Random r = new Random(5);
        for (int i = 0; i < 400_000; i++) {
            double d = Double.longBitsToDouble(r.nextLong());
            if (!Double.isNaN(d)) {
                same(Double.toString(d));
            }
            same(Double.toString(r.nextGaussian() * Math.pow(10, r.nextInt(40) - 20)));
        }
    }

    @Test
    void longDigitStringsWithWideExponents() {
        Random r = new Random(6);
        for (int i = 0; i < 400_000; i++) {
            int digits = 15 + r.nextInt(5);
            StringBuilder sb = new StringBuilder();
            sb.append((char) ('1' + r.nextInt(9)));
            for (int k = 1; k < digits; k++) {
                sb.append((char) ('0' + r.nextInt(10)));
            }
            if (r.nextBoolean()) {
                sb.insert(1 + r.nextInt(digits - 1), '.');
            }
            sb.append('e').append(r.nextInt(700) - 360);
            same(sb.toString());
        }
    }

    @Test
    void halfWayAndBoundaryCases() {
        // 2^53 + 1 and + 3 lie exactly half-way: ties go to the even mantissa.
        for (String s : new String[] {"9007199254740993", "9007199254740995", "900719925474099.3e1", "9007199254740993e0",
            "18014398509481985", "18014398509481987", "4503599627370497.5", "2.2250738585072014E-308",
            "2.2250738585072011E-308", "4.9E-324", "1.7976931348623157E308", "1.7976931348623158E308",
            "1.7976931348623159E308", "9999999999999999999", "9999999999999999999e-400", "1e-400", "1e400",
            "0.000000000000000000000000000000000000000000001", "123456789012345678e-5", "1.00000000000000011102230246251565e0",
            "1.0000000000000002220446049250313", "0.1", "0.2", "0.3", "1e23", "8.41e21", "5e-324", "2.4703282292062327E-324"}) {
            same(s);
            same("-" + s);
        }
        // Exact decimal expansions of the midpoints between neighbouring doubles (many digits: JDK path).
        Random r = new Random(8);
        for (int i = 0; i < 2000; i++) {
            double d = Math.abs(Double.longBitsToDouble(r.nextLong() & 0x7FEFFFFFFFFFFFFFL));
            BigDecimal mid = new BigDecimal(d).add(new BigDecimal(Math.nextUp(d))).divide(BigDecimal.valueOf(2));
            same(mid.toString());
            same(mid.round(new java.math.MathContext(19)).toString());
            same(mid.round(new java.math.MathContext(17)).toString());
        }
    }

    @Test
    void theFastPathDecidesAlmostEverything() {
        // So the path is really taken (the JDK fallback alone would pass the tests above).
        Random r = new Random(9);
        int decided = 0;
        int n = 100_000;
        for (int i = 0; i < n; i++) {
            long w = 10_000_000_000_000_000L + (r.nextLong() & Long.MAX_VALUE) % 90_000_000_000_000_000L;
            int q = r.nextInt(590) - 300; // results in the normal range (larger q overflow)
            double v = PlainNumbers.productOfPowerOfFive(w, q);
            if (!Double.isNaN(v)) {
                decided++;
                assertEquals(Double.parseDouble(w + "e" + q), v, w + "e" + q);
            }
        }
        assertTrue(decided > n * 99 / 100, "decided " + decided + " of " + n);
    }
}
