package macs.ofai.learning.data;

/**
 * The numbers of the learning architecture's files and parameters: plain decimal numbers only.
 *
 * <p>A number is {@code [+-]? (digits [. digits*] | . digits) ([eE] [+-]? digits)?} in ASCII
 * digits, with white space around it ignored. Refused, though Java's own parsers accept them:
 * {@code NaN}, {@code Infinity}, literals that overflow a double ({@code 1e400}; underflow to
 * zero is accepted), hexadecimal ({@code 0x1p3}), Java's type suffixes ({@code 1d}, {@code 2f},
 * {@code 3L}), and digits of other scripts ({@code ٣}, {@code ３}). Integers are
 * {@code [+-]? digits} in ASCII within the range of their type.
 *
 * <p>Doubles are parsed without building a String on the common path: the reading of
 * {@code trajectory.xml} parses millions of them.
 */
public final class PlainNumbers {
    private static final double[] POW10 = {
        1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
        1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
    };

    private PlainNumbers() {
    }

    /**
     * The double written in {@code s}, a plain decimal number (see the class description).
     *
     * @param what what the number is, for the message ("parameter Threshold")
     * @throws NumberFormatException naming {@code what} and the text, saying why it is refused
     */
    public static double parseDouble(String s, String what) {
        double d = parseDouble(s);
        if (Double.isNaN(d)) {
            throw new NumberFormatException(what + ": '" + abbreviate(s.strip()) + "' is "
                    + (isPlainDecimal(s) ? "too large for a double" : "not a number (plain decimal digits only)"));
        }
        return d;
    }

    /** Whether {@code s} (white space around it ignored) has the grammar of a plain decimal number. */
    public static boolean isPlainDecimal(CharSequence s) {
        int from = 0;
        int to = s.length();
        while (from < to && s.charAt(from) <= ' ') {
            from++;
        }
        while (to > from && s.charAt(to - 1) <= ' ') {
            to--;
        }
        return isPlainDecimal(s, from, to);
    }

    private static boolean isPlainDecimal(CharSequence s, int from, int to) {
        int i = from;
        if (i < to && (s.charAt(i) == '-' || s.charAt(i) == '+')) {
            i++;
        }
        int digits = 0;
        while (i < to && isDigit(s.charAt(i))) {
            i++;
            digits++;
        }
        if (i < to && s.charAt(i) == '.') {
            i++;
            while (i < to && isDigit(s.charAt(i))) {
                i++;
                digits++;
            }
        }
        if (digits == 0) {
            return false;
        }
        if (i < to && (s.charAt(i) == 'e' || s.charAt(i) == 'E')) {
            i++;
            if (i < to && (s.charAt(i) == '-' || s.charAt(i) == '+')) {
                i++;
            }
            int e = 0;
            while (i < to && isDigit(s.charAt(i))) {
                i++;
                e++;
            }
            if (e == 0) {
                return false;
            }
        }
        return i == to;
    }

    private static boolean isDigit(char c) {
        return c >= '0' && c <= '9';
    }

    /**
     * The long written in {@code s[from, to)}: {@code [+-]? digits} in ASCII, nothing around it.
     *
     * @throws NumberFormatException if it is anything else or out of the range of a long
     */
    public static long parseLong(CharSequence s, int from, int to) {
        int i = from;
        boolean negative = false;
        if (i < to && (s.charAt(i) == '-' || s.charAt(i) == '+')) {
            negative = s.charAt(i) == '-';
            i++;
        }
        if (i == to) {
            throw new NumberFormatException("'" + abbreviate(s.subSequence(from, to).toString()) + "' is not an integer");
        }
        long v = 0; // accumulated negatively: the range of a long is one larger below zero
        for (; i < to; i++) {
            char c = s.charAt(i);
            if (!isDigit(c)) {
                throw new NumberFormatException("'" + abbreviate(s.subSequence(from, to).toString())
                        + "' is not an integer (plain ASCII digits)");
            }
            int d = c - '0';
            if (v < (Long.MIN_VALUE + d) / 10) {
                throw new NumberFormatException("'" + abbreviate(s.subSequence(from, to).toString())
                        + "' is out of the range of a long");
            }
            v = v * 10 - d;
        }
        if (!negative) {
            if (v == Long.MIN_VALUE) {
                throw new NumberFormatException("'" + abbreviate(s.subSequence(from, to).toString())
                        + "' is out of the range of a long");
            }
            v = -v;
        }
        return v;
    }

    /**
     * The long written in {@code s}, white space around it ignored.
     *
     * @throws NumberFormatException if it is not {@code [+-]? digits} in ASCII within the range
     */
    public static long parseLong(CharSequence s) {
        int from = 0;
        int to = s.length();
        while (from < to && s.charAt(from) <= ' ') {
            from++;
        }
        while (to > from && s.charAt(to - 1) <= ' ') {
            to--;
        }
        return parseLong(s, from, to);
    }

    /**
     * The int written in {@code s}, white space around it ignored.
     *
     * @throws NumberFormatException if it is not {@code [+-]? digits} in ASCII within the range
     */
    public static int parseInt(CharSequence s) {
        long v = parseLong(s);
        if (v < Integer.MIN_VALUE || v > Integer.MAX_VALUE) {
            throw new NumberFormatException("'" + abbreviate(s.toString().strip()) + "' is out of the range of an int");
        }
        return (int) v;
    }

    private static String abbreviate(String s) {
        return s.length() <= 60 ? s : s.substring(0, 57) + "...";
    }

    /**
     * The double written in {@code s} (white space around it ignored), or NaN where {@code s} is
     * not a plain decimal number (see the class description) or overflows a double.
     *
     * <p>Decimals of at most 15 significant digits and a decimal exponent within ±22 are computed
     * exactly as one correctly rounded multiplication or division of two exactly representable
     * doubles (Clinger's fast path); up to 19 significant digits by
     * {@link #productOfPowerOfFive}; both give the same double as {@link Double#parseDouble},
     * which decides everything else.
     */
    public static double parseDouble(CharSequence s) {
        int from = 0;
        int to = s.length();
        while (from < to && s.charAt(from) <= ' ') {
            from++;
        }
        while (to > from && s.charAt(to - 1) <= ' ') {
            to--;
        }
        if (from == to) {
            return Double.NaN;
        }
        double fast = fastPath(s, from, to);
        if (!Double.isNaN(fast)) {
            return fast;
        }
        if (!isPlainDecimal(s, from, to)) {
            return Double.NaN; // no hex, suffixes, Infinity, NaN or other scripts' digits reach the JDK
        }
        try {
            double d = Double.parseDouble(s.subSequence(from, to).toString());
            return Double.isInfinite(d) ? Double.NaN : d;
        } catch (NumberFormatException e) {
            return Double.NaN;
        }
    }

    private static double fastPath(CharSequence s, int from, int to) {
        int i = from;
        boolean negative = false;
        char c = s.charAt(i);
        if (c == '-' || c == '+') {
            negative = c == '-';
            i++;
        }
        long mantissa = 0;   // unsigned: up to 19 significant digits
        int digits = 0;      // significant digits taken into the mantissa
        int exponent = 0;
        boolean any = false;
        for (; i < to; i++) {
            c = s.charAt(i);
            if (c < '0' || c > '9') {
                break;
            }
            any = true;
            if (mantissa == 0 && c == '0') {
                continue;
            }
            if (++digits > 19) {
                return Double.NaN;
            }
            mantissa = mantissa * 10 + (c - '0');
        }
        if (i < to && s.charAt(i) == '.') {
            i++;
            for (; i < to; i++) {
                c = s.charAt(i);
                if (c < '0' || c > '9') {
                    break;
                }
                any = true;
                exponent--;
                if (mantissa == 0 && c == '0') {
                    continue;
                }
                if (++digits > 19) {
                    return Double.NaN;
                }
                mantissa = mantissa * 10 + (c - '0');
            }
        }
        if (!any) {
            return Double.NaN;
        }
        if (i < to && (s.charAt(i) == 'e' || s.charAt(i) == 'E')) {
            i++;
            boolean expNegative = false;
            if (i < to && (s.charAt(i) == '-' || s.charAt(i) == '+')) {
                expNegative = s.charAt(i) == '-';
                i++;
            }
            int e = 0;
            int expDigits = 0;
            for (; i < to; i++) {
                c = s.charAt(i);
                if (c < '0' || c > '9' || ++expDigits > 4) {
                    return Double.NaN;
                }
                e = e * 10 + (c - '0');
            }
            if (expDigits == 0) {
                return Double.NaN;
            }
            exponent += expNegative ? -e : e;
        }
        if (i != to) {
            return Double.NaN;
        }
        return ofDecimal(negative, mantissa, digits, exponent);
    }

    /**
     * The double nearest to ±{@code significand} × 10^{@code exponent} — a decimal of
     * {@code digits} (at most 19) significant digits whose digits a parser has already taken —
     * or NaN where this fast computation cannot decide it (the caller then parses the text with
     * {@link #parseDouble(CharSequence)}, which leaves those to {@link Double#parseDouble}). Zero
     * keeps its sign.
     *
     * @param significand the digits as an unsigned number, without leading zeros
     */
    public static double ofDecimal(boolean negative, long significand, int digits, int exponent) {
        double v;
        if (significand == 0) {
            v = 0.0;
        } else if (digits > 19) {
            return Double.NaN;
        } else if (digits <= 15 && exponent >= 0 && exponent <= 22) {
            v = (double) significand * POW10[exponent];
        } else if (digits <= 15 && exponent < 0 && exponent >= -22) {
            v = (double) significand / POW10[-exponent];
        } else {
            v = productOfPowerOfFive(significand, exponent);
            if (Double.isNaN(v)) {
                return Double.NaN;
            }
        }
        return negative ? -v : v;
    }

    // ------------------------------------------------------------------ 17-digit numbers

    private static final int MIN_Q = -342;
    private static final int MAX_Q = 308;
    /** For each decimal exponent q: 5^q as a 128-bit P (top bit set) and e with P = floor(5^q / 2^e). */
    private static final long[] P_HI = new long[MAX_Q - MIN_Q + 1];
    private static final long[] P_LO = new long[MAX_Q - MIN_Q + 1];
    private static final int[] P_EXP = new int[MAX_Q - MIN_Q + 1];

    static {
        java.math.BigInteger five = java.math.BigInteger.valueOf(5);
        java.math.BigInteger mask = java.math.BigInteger.ONE.shiftLeft(64).subtract(java.math.BigInteger.ONE);
        for (int q = MIN_Q; q <= MAX_Q; q++) {
            java.math.BigInteger p;
            int e;
            if (q >= 0) {
                java.math.BigInteger b = five.pow(q);
                e = b.bitLength() - 128;
                p = e <= 0 ? b.shiftLeft(-e) : b.shiftRight(e);
            } else {
                java.math.BigInteger d = five.pow(-q);
                int k = 127 + d.bitLength();
                p = java.math.BigInteger.ONE.shiftLeft(k).divide(d);
                e = -k;
            }
            P_HI[q - MIN_Q] = p.shiftRight(64).longValue();
            P_LO[q - MIN_Q] = p.and(mask).longValue();
            P_EXP[q - MIN_Q] = e;
        }
    }

    /**
     * The double nearest to {@code w × 10^q} ({@code w} unsigned, non-zero), or NaN where this
     * method cannot decide it, which then falls back to {@link Double#parseDouble}.
     *
     * <p>Method (after Eisel and Lemire's): with P = floor(5^q / 2^e) of 128 bits, the exact
     * product w·5^q/2^e lies in [w·P, w·P + w). Where every number of that interval rounds to the
     * same 53-bit mantissa — the bits below the rounding position are not within 2^64 of the
     * half-way point — that mantissa is the correctly rounded one. Otherwise (near half-way, and
     * for results outside the normal range) the JDK decides.
     */
    static double productOfPowerOfFive(long w, int q) {
        if (q < MIN_Q || q > MAX_Q) {
            return Double.NaN;
        }
        int lz = Long.numberOfLeadingZeros(w);
        long wn = w << lz;
        long pHi = P_HI[q - MIN_Q];
        long pLo = P_LO[q - MIN_Q];
        long a0 = wn * pLo;
        long lowHigh = Math.unsignedMultiplyHigh(wn, pLo);
        long midLow = wn * pHi;
        long a2 = Math.unsignedMultiplyHigh(wn, pHi);
        long a1 = midLow + lowHigh;
        if (Long.compareUnsigned(a1, midLow) < 0) {
            a2++;
        }
        int sh = a2 < 0 ? 11 : 10;     // bits of a2 below the 53-bit mantissa
        long half = 1L << (sh - 1);
        long low = half - 1;
        long m = a2 >>> sh;
        if ((a2 & half) == 0) {
            if ((a2 & low) == low && a1 == -1L) {
                return Double.NaN;     // adding less than 2^64 could reach half-way
            }
        } else {
            if ((a2 & low) == 0 && a1 == 0 && a0 == 0) {
                return Double.NaN;     // exactly half-way at the lower end: ties need the exact value
            }
            m++;
        }
        // value = m × 2^(bits below the mantissa in the 192-bit product + e + q − lz)
        int e2 = (sh + 128) + P_EXP[q - MIN_Q] + q - lz;
        if (m == 1L << 53) {
            m >>>= 1;
            e2++;
        }
        int biased = e2 + 52 + 1023;
        if (biased < 1 || biased > 2046) {
            return Double.NaN;         // subnormal or overflow: the JDK decides
        }
        return Double.longBitsToDouble(((long) biased << 52) | (m & ((1L << 52) - 1)));
    }
}
