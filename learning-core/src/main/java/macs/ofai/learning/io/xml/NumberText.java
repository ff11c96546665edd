package macs.ofai.learning.io.xml;

/**
 * Parsing numbers from character sequences without building a String on the common path: the
 * reading of {@code trajectory.xml} parses millions of them.
 */
final class NumberText {
    private static final double[] POW10 = {
        1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
        1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
    };

    private NumberText() {
    }

    /**
     * The double written in {@code s} (white space around it ignored), or NaN where {@code s} is
     * not a number (or is "NaN").
     *
     * <p>Decimals of at most 15 significant digits and a decimal exponent within ±22 are computed
     * exactly as one correctly rounded multiplication or division of two exactly representable
     * doubles (Clinger's fast path), which gives the same double as {@link Double#parseDouble};
     * everything else goes to {@link Double#parseDouble}.
     */
    static double parseDouble(CharSequence s) {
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
        try {
            return Double.parseDouble(s.subSequence(from, to).toString());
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
        long mantissa = 0;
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
            if (++digits > 15) {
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
                if (++digits > 15) {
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
        double v;
        if (mantissa == 0) {
            v = 0.0;
        } else if (exponent >= 0 && exponent <= 22) {
            v = (double) mantissa * POW10[exponent];
        } else if (exponent < 0 && exponent >= -22) {
            v = (double) mantissa / POW10[-exponent];
        } else {
            return Double.NaN;
        }
        return negative ? -v : v;
    }
}
