package macs.ofai.learning.comparison;

/**
 * The numeric inner loops of the Double comparators, each with one defined summation order so
 * that every implementation returns the same bits.
 *
 * <p><b>The order.</b> A sum of {@code m} terms {@code t_0 … t_{m−1}} is taken in 8 interleaved
 * partial sums: {@code p_j} adds, in ascending {@code k} and starting from 0, the terms with
 * {@code k ≡ j (mod 8)} among the first {@code 8·⌊m/8⌋}; they are joined as
 * {@code ((p_0+p_4) + (p_2+p_6)) + ((p_1+p_5) + (p_3+p_7))}, and the remaining {@code m mod 8}
 * terms are then added one by one in ascending {@code k}. A product term {@code x·y} of a dot
 * product is added with a fused multiply-add ({@link Math#fma}: one rounding). That is what two
 * 4-lane vectors do, and what the scalar loop imitates; so the vector kernels (the JDK's Vector
 * API, where the module {@code jdk.incubator.vector} is present) and the scalar ones give the
 * same bits, and so do a pair compared alone and within a batch.
 *
 * <p>Which implementation runs: {@link #BEST}, the vector one where the module
 * {@code jdk.incubator.vector} is in the boot layer (start the JVM with
 * {@code --add-modules jdk.incubator.vector}) and the hardware has 256-bit vectors, else the scalar
 * one; the system property {@code macs.kernels=scalar} forces the scalar one.
 */
abstract class Kernels {

    /** The partial sums of the defined order. */
    static final int LANES = 8;

    /** The number of terms after which the area kernel tests its early exit. */
    static final int EXIT_BLOCK = 64;

    /** The fastest implementation available in this JVM. */
    static final Kernels BEST = choose();

    private static Kernels choose() {
        if ("scalar".equals(System.getProperty("macs.kernels"))) {
            return ScalarKernels.INSTANCE;
        }
        if (ModuleLayer.boot().findModule("jdk.incubator.vector").isEmpty()) {
            return ScalarKernels.INSTANCE;
        }
        try {
            Class<?> c = Class.forName("macs.ofai.learning.comparison.VectorKernels", true,
                    Kernels.class.getClassLoader());
            Kernels k = (Kernels) c.getDeclaredField("INSTANCE").get(null);
            return k != null ? k : ScalarKernels.INSTANCE;
        } catch (ReflectiveOperationException | LinkageError e) {
            // the module is there but not readable or not usable: the scalar kernels give the same bits
            return ScalarKernels.INSTANCE;
        }
    }

    /** The name of the implementation ("vector" or "scalar"), for benchmarks and logs. */
    abstract String name();

    /**
     * The area distance of {@code x[xo..xo+n)} and {@code y[yo..yo+n)}:
     * {@code min(1, Σ|x−y| / Σ max(|x|,|y|))}, 0 where the second sum is 0; both sums in the
     * defined order. Returns {@link Double#POSITIVE_INFINITY} instead where {@code Σ|x−y|}
     * exceeds {@code exitAt}: the kernel stops as soon as a partial sum (taken in the same order,
     * so never above the whole sum) does, testing every {@value #EXIT_BLOCK} terms.
     */
    abstract double area(double[] x, int xo, double[] y, int yo, int n, double exitAt);

    /**
     * {@code Σ_{k<n} |x[xo+k] − y[yo+k]|} in the defined order, or {@link Double#POSITIVE_INFINITY}
     * where it exceeds {@code exitAt} (tested as in {@link #area}).
     */
    abstract double l1(double[] x, int xo, double[] y, int yo, int n, double exitAt);

    /**
     * {@code out[off + r] = l1(x, xo, y, yo_r, n, ∞)} for the four rows {@code yo_0 … yo_3} of
     * {@code y}: the same bits as four calls, computed in one pass that loads {@code x} once for
     * all four and pays a loop's set-up once, where a single pair of 256 samples spends as much
     * on entering its loop as on summing.
     */
    abstract void l1Rows4(double[] x, int xo, double[] y, int yo0, int yo1, int yo2, int yo3, int n,
            double[] out, int off);

    /** {@code Σ_{k<n} |x[xo+k]|} in the defined order. */
    abstract double sumAbs(double[] x, int xo, int n);

    /**
     * The area distance, given each series' {@code Σ|x|} where the series has no negative value
     * and −1 where it has: for two series without negative values
     * {@code Σ max(x,y) = (Σx + Σy + Σ|x−y|)/2} (as {@code max(a,b) = (a + b + |a−b|)/2}), so
     * only {@code Σ|x−y|} is summed per pair and {@code d = Σ|x−y| / (0.5·((Σx + Σy) + Σ|x−y|))};
     * otherwise {@link #area}. Returns infinity where {@code Σ|x−y|} exceeds {@code exitAt}.
     */
    final double area(double[] x, int xo, double sx, double[] y, int yo, double sy, int n, double exitAt) {
        if (sx < 0 || sy < 0) {
            return area(x, xo, y, yo, n, exitAt);
        }
        return areaFromL1(l1(x, xo, y, yo, n, exitAt), sx, sy);
    }

    /**
     * The area distance of two series without negative values from their {@code Σ|x−y| = l} and
     * their sums {@code sx}, {@code sy}: {@code l / (0.5·((sx + sy) + l))}, at most 1, 0 where
     * the denominator is 0; infinity where {@code l} is (the exit bound passed, or the sum overflowed).
     */
    static double areaFromL1(double l, double sx, double sy) {
        if (l == Double.POSITIVE_INFINITY) {
            return l;
        }
        double den = 0.5 * ((sx + sy) + l);
        return den == 0.0 ? 0.0 : Math.min(1.0, l / den);
    }

    /** {@code Σ|x|} of {@code x[xo..xo+n)} where no value is negative, else −1 (see {@link #area(double[], int, double, double[], int, double, int, double)}). */
    final double nonNegativeSum(double[] x, int xo, int n) {
        for (int k = 0; k < n; k++) {
            if (!(x[xo + k] >= 0.0)) {
                return -1.0;
            }
        }
        return sumAbs(x, xo, n);
    }

    /** {@code Σ_{k<m} x[xo+k]·y[yo+k]} in the defined order. */
    abstract double dot(double[] x, int xo, double[] y, int yo, int m);

    /**
     * The lagged dot products {@code out[off + step·q] = dot(a, 0, b, lag, n − lag)} for
     * {@code lag = firstLag + q}, {@code q < count}: the same bits as {@link #dot}, computed for
     * several lags at once.
     *
     * @throws IllegalArgumentException if a lag is negative or above {@code n}
     */
    abstract void lagDots(double[] a, double[] b, int n, int firstLag, int count, double[] out, int off, int step);

    /**
     * The largest clamped correlation over lags {@code t < count}: per lag
     * {@code r = (m·cross − sx·sy) / √(vx·vy)} (products rounded one by one), where {@code vx}
     * or {@code vy} of −1 marks a constant window: both constant give 1, one gives 0; then
     * {@code c = min(1, r)} where {@code r > 0}, else 0 (a NaN r from overflowing data counts 0).
     * Returns the largest c, 0 if none is positive. The maximum is exact in any order.
     */
    abstract double maxCorrelation(double[] cross, double[] m, double[] sx, double[] vx, double[] sy, double[] vy,
                                   int count);

    /** The clamped correlation of one lag, as in {@link #maxCorrelation}. */
    static double correlation(double m, double cross, double sx, double vx, double sy, double vy) {
        double r;
        if (vx < 0 || vy < 0) {
            r = vx < 0 && vy < 0 ? 1.0 : 0.0;
        } else {
            r = (m * cross - sx * sy) / Math.sqrt(vx * vy);
        }
        return r > 0.0 ? Math.min(1.0, r) : 0.0;
    }

    /**
     * Joins the 8 partial sums of the defined order:
     * {@code ((p0+p4) + (p2+p6)) + ((p1+p5) + (p3+p7))}.
     */
    static double join(double p0, double p1, double p2, double p3, double p4, double p5, double p6, double p7) {
        return ((p0 + p4) + (p2 + p6)) + ((p1 + p5) + (p3 + p7));
    }

    static void checkLags(int n, int firstLag, int count) {
        if (firstLag < 0 || count < 0 || (long) firstLag + count - 1 > n) {
            throw new IllegalArgumentException("lags " + firstLag + ".." + (firstLag + count - 1)
                    + " outside 0.." + n);
        }
    }
}
