package macs.ofai.learning.comparison;

import java.util.List;

import macs.ofai.learning.data.GenericTrajectory;

/**
 * Compares trajectories of {@link Double} by shape (spec 2.4, "cross-correlation"):
 * {@code d = 1 − max(0, max_lag r(lag))}, where {@code r(lag)} is the Pearson correlation of the
 * overlapping parts of the two trajectories shifted by {@code lag}, over {@code |lag| ≤ 10 %} of the
 * common length (DESIGN 4). A constant trajectory correlates 1 with a constant one and 0 with any
 * other; so scale and offset never matter, shape does.
 *
 * <p>Per lag, the overlap's sums and sums of squares are computed once per trajectory; only the
 * cross sums are computed per pair: directly, several lags at a time on the Vector API where
 * present ({@link Kernels}), O(n · lags) a pair; for series of about 1,200 samples and
 * more by FFT, O(n log n) a pair, equal to the direct sums within about 1e−13 relative to the
 * series' norms (a correlation within about 1e−12).
 */
public final class ComparatorDoubleCorrelation implements Comparator<Double> {

    /** Default threshold: correlation of at least 0.8 at some small lag is "the same shape". */
    public static final double DEFAULT_THRESHOLD = 0.2;

    /** The largest lag, as a fraction of the common length. */
    public static final double MAX_LAG_FRACTION = 0.1;

    /** Relative variance under which an overlap counts as constant. */
    private static final double CONSTANT = 1e-12;

    @Override
    public Class<Double> getType() {
        return Double.class;
    }

    @Override
    public String getName() {
        return "java.lang.Double-Correlation";
    }

    @Override
    public double getDefaultThreshold() {
        return DEFAULT_THRESHOLD;
    }

    @Override
    public double compare(GenericTrajectory<Double> a, GenericTrajectory<Double> b) {
        if (a.isEmpty() || b.isEmpty()) {
            return a.isEmpty() && b.isEmpty() ? 0.0 : 1.0;
        }
        int n = TimeAxis.commonLength(a.size(), b.size());
        Series x = new Series(TimeAxis.resample(a, n));
        Series y = new Series(TimeAxis.resample(b, n));
        return distance(x, y);
    }

    /** Largest lag for common length n. */
    static int maxLag(int n) {
        return (int) Math.floor(MAX_LAG_FRACTION * n);
    }

    /**
     * The cost of one complex butterfly of the FFT in multiply-adds of the direct kernel, as
     * measured on this kind of machine (AVX2, 2 cores; see bench/README.md): the FFT takes over
     * from about 1,200 samples.
     */
    private static final long FFT_COST = 25;

    /** Spectra of at most this many values are kept with their series (8 bytes each). */
    private static final int KEPT_SPECTRUM = 1 << 25;

    /**
     * Whether series of length n are correlated by FFT: where its cost,
     * {@code FFT_COST · N/2 · log₂(N/2)} for the transform size N, is below that of the direct
     * cross sums, {@code n · (2·maxLag + 1)} multiply-adds.
     */
    static boolean byFft(int n) {
        int maxLag = maxLag(n);
        long direct = (long) n * (2L * maxLag + 1);
        if (direct < 1 << 16) {
            return false;
        }
        long half = Fft.size(n, maxLag) / 2;
        return direct > FFT_COST * half * Long.numberOfTrailingZeros(half);
    }

    /**
     * The distance of two series of one length: the minimum over lags of
     * {@code 1 − max(0, r(lag))}. The cross sums of all lags are summed in the order of
     * {@link Kernels} (several lags at once), or for long series (see {@link #byFft}) by FFT,
     * within about {@code 1e−13} of that; either way {@link #compare} and the batch give the same
     * value to the bit.
     */
    static double distance(Series x, Series y) {
        return distance(x, y, Kernels.BEST);
    }

    static double distance(Series x, Series y, Kernels k) {
        int n = x.c.length;
        if (x.constant || y.constant) {
            return x.constant && y.constant ? 0.0 : 1.0;
        }
        int maxLag = x.maxLag;
        double[] cross = new double[2 * maxLag + 1];
        if (byFft(n)) {
            int size = Fft.size(n, maxLag);
            Fft.crossSums(x.spectrum(size), y.spectrum(size), size, maxLag, cross);
        } else {
            crossSums(x, y, k, cross);
        }
        return distanceFromCrossSums(x, y, cross, k);
    }

    /**
     * The least lag distance given the cross sums of every lag ({@code cross[maxLag + lag]}):
     * {@code 1 − c} for the largest clamped correlation c (see {@link Kernels#maxCorrelation});
     * {@code 1 − c} is monotone, so that is the least {@code 1 − c(lag)}.
     */
    static double distanceFromCrossSums(Series x, Series y, double[] cross) {
        return distanceFromCrossSums(x, y, cross, Kernels.BEST);
    }

    static double distanceFromCrossSums(Series x, Series y, double[] cross, Kernels k) {
        return 1.0 - k.maxCorrelation(cross, x.lagLength, x.asXSum, x.asXVar, y.asYSum, y.asYVar, cross.length);
    }

    /** The direct cross sums {@code cross[maxLag + L] = Σ x.c[p]·y.c[p+L]} in the defined order. */
    static void crossSums(Series x, Series y, Kernels k, double[] cross) {
        int n = x.c.length;
        int maxLag = x.maxLag;
        // lag L ≥ 0 pairs x[p] with y[p+L]; lag −a pairs y[p] with x[p+a]
        k.lagDots(x.c, y.c, n, 0, maxLag + 1, cross, maxLag, 1);
        k.lagDots(y.c, x.c, n, 1, maxLag, cross, maxLag - 1, -1);
    }

    /**
     * {@code 1 − c(lag)} for the overlap of lag {@code lag} with cross sum {@code cross}
     * (Σ x.c[p]·y.c[p+lag]), c as in {@link Kernels#maxCorrelation}.
     */
    private static double lagDistance(Series x, Series y, int lag, double cross) {
        int t = x.maxLag + lag;
        return 1.0 - Kernels.correlation(x.lagLength[t], cross, x.asXSum[t], x.asXVar[t], y.asYSum[t], y.asYVar[t]);
    }

    /**
     * Whether {@code distance(x, y) <= threshold}, trying the lags one by one (0, 1, −1, 2, …)
     * and stopping at the first that qualifies. Each lag's cross sum is summed in the same order
     * as in {@link #distance}, so the answer is exactly {@code distance(x, y) <= threshold}.
     */
    static boolean within(Series x, Series y, double threshold, Kernels k) {
        int n = x.c.length;
        if (x.constant || y.constant) {
            return (x.constant && y.constant ? 0.0 : 1.0) <= threshold;
        }
        if (byFft(n)) {
            return distance(x, y, k) <= threshold;
        }
        int maxLag = x.maxLag;
        double[] xc = x.c;
        double[] yc = y.c;
        for (int s = 0; s <= 2 * maxLag; s++) {
            int lag = (s & 1) == 1 ? (s + 1) / 2 : -(s / 2);
            double cross = lag >= 0 ? k.dot(xc, 0, yc, lag, n - lag) : k.dot(yc, 0, xc, -lag, n + lag);
            if (lagDistance(x, y, lag, cross) <= threshold) {
                return true;
            }
        }
        return 1.0 <= threshold;
    }

    /**
     * A series centred on its mean, with prefix sums, and the sum, variance term
     * ({@code m·Σc² − (Σc)²}) and constancy of each window a lag compares: head windows
     * {@code [0, n−a)} at index a, tail windows {@code [a, n)} at index maxLag + a.
     */
    static final class Series {
        final double[] c;
        final double[] prefix;
        final boolean constant;
        final int maxLag;
        final double[] windowSum;
        final double[] windowVar;
        final boolean[] windowConstant;
        /** Per lag (index maxLag + lag): the overlap's length. */
        final double[] lagLength;
        /** Per lag: the sum and variance term of the window the lag compares, as x and as y. */
        final double[] asXSum;
        final double[] asXVar;
        final double[] asYSum;
        final double[] asYVar;
        private volatile double[] spectrum;

        Series(double[] v) {
            int n = v.length;
            double mean = 0;
            double min = Double.POSITIVE_INFINITY;
            double max = Double.NEGATIVE_INFINITY;
            for (double d : v) {
                mean += d;
                min = Math.min(min, d);
                max = Math.max(max, d);
            }
            mean /= Math.max(n, 1);
            constant = n == 0 || min == max;
            c = new double[n];
            prefix = new double[n + 1];
            double[] prefixSq = new double[n + 1];
            for (int i = 0; i < n; i++) {
                c[i] = v[i] - mean;
                prefix[i + 1] = prefix[i] + c[i];
                prefixSq[i + 1] = prefixSq[i] + c[i] * c[i];
            }
            maxLag = maxLag(n);
            int windows = 2 * maxLag + 1;
            windowSum = new double[windows];
            windowVar = new double[windows];
            windowConstant = new boolean[windows];
            for (int w = 0; w < windows; w++) {
                int a = w <= maxLag ? w : w - maxLag;
                int from = w <= maxLag ? 0 : a;
                int m = n - a;
                double s = prefix[from + m] - prefix[from];
                double q = prefixSq[from + m] - prefixSq[from];
                double var = m * q - s * s;
                windowSum[w] = s;
                windowVar[w] = var;
                windowConstant[w] = var <= CONSTANT * m * q + Double.MIN_NORMAL;
            }
            // in lag order t = maxLag + lag: x's window is its head for lag ≥ 0 and its tail for
            // lag < 0, y's the other way round; −1 marks a constant window's variance term
            lagLength = new double[windows];
            asXSum = new double[windows];
            asXVar = new double[windows];
            asYSum = new double[windows];
            asYVar = new double[windows];
            for (int t = 0; t < windows; t++) {
                int lag = t - maxLag;
                int a = Math.abs(lag);
                int wx = lag >= 0 ? a : maxLag + a;
                int wy = lag > 0 ? maxLag + a : a;
                lagLength[t] = n - a; // at least 2 for a series that is not constant (n ≥ 2, a ≤ n/10)
                asXSum[t] = windowSum[wx];
                asXVar[t] = windowConstant[wx] ? -1.0 : windowVar[wx];
                asYSum[t] = windowSum[wy];
                asYVar[t] = windowConstant[wy] ? -1.0 : windowVar[wy];
            }
        }

        double sum(int from, int m) {
            return prefix[from + m] - prefix[from];
        }

        /** The spectrum of the centred series for transforms of {@code size}; kept where small. */
        double[] spectrum(int size) {
            double[] s = spectrum;
            if (s != null && s.length == size + 2) {
                return s;
            }
            s = Fft.spectrum(c, size);
            if (s.length <= KEPT_SPECTRUM) {
                spectrum = s;
            }
            return s;
        }
    }

    @Override
    public DistanceBatch prepare(List<GenericTrajectory<Double>> trajectories) {
        return new CorrelationBatch(trajectories, Kernels.BEST);
    }

    /** Blocks of the piecewise-aggregate bound of the batch's {@code within}. */
    static final int BOUND_BLOCKS = 16;

    static final class CorrelationBatch extends NumericBatch {
        private final Kernels kernels;
        private final Series[] series;
        private final java.util.concurrent.ConcurrentHashMap<Long, Series> other = new java.util.concurrent.ConcurrentHashMap<>();
        /**
         * bound[i][w]: for series i and window w (head windows [0, n−a) at w = a, tail windows
         * [a, n) at w = maxLag + a), the sums of the window's z-normalised values over each block
         * divided by √(block width); NaN where the window is constant.
         */
        private final double[][] bound;
        private final int maxLag;
        /**
         * Per lag (index lag + maxLag), the offsets in {@link #bound} of the x and the y window:
         * x's is the head window for lag ≥ 0 and the tail window for lag &lt; 0, y's the other
         * way round.
         */
        private final int[] xWindow;
        private final int[] yWindow;

        /** The batch of {@code ts}, summing with {@code kernels}. */
        CorrelationBatch(List<GenericTrajectory<Double>> ts, Kernels kernels) {
            super(ts);
            this.kernels = kernels;
            series = new Series[ts.size()];
            int n = length();
            maxLag = maxLag(n);
            xWindow = new int[2 * maxLag + 1];
            yWindow = new int[2 * maxLag + 1];
            for (int lag = -maxLag; lag <= maxLag; lag++) {
                int a = Math.abs(lag);
                xWindow[lag + maxLag] = (lag >= 0 ? a : maxLag + a) * BOUND_BLOCKS;
                yWindow[lag + maxLag] = (lag > 0 ? maxLag + a : a) * BOUND_BLOCKS;
            }
            bound = new double[ts.size()][];
            if (uniformLength()) {
                BlockLayout layout = new BlockLayout(n, maxLag);
                for (int i = 0; i < ts.size(); i++) {
                    if (sizeOf(i) > 0) {
                        series[i] = new Series(java.util.Arrays.copyOfRange(matrix, i * n, (i + 1) * n));
                        bound[i] = boundOf(series[i], layout);
                    }
                }
            }
        }

        /**
         * Where the blocks of each window lie and the square roots of their widths: the same for
         * every series of a length, so made once per batch instead of once per series (the square
         * roots were most of the work of {@link #boundOf}).
         */
        static final class BlockLayout {
            final int maxLag;
            /** Per window w and block b, at w·(BLOCKS+1) + b: where the block begins; + BLOCKS: where the last ends. */
            final int[] edge;
            /** Per window w and block b, at w·BLOCKS + b: √(the block's width). */
            final double[] rootWidth;

            BlockLayout(int n, int maxLag) {
                this.maxLag = maxLag;
                int windows = 2 * maxLag + 1;
                edge = new int[windows * (BOUND_BLOCKS + 1)];
                rootWidth = new double[windows * BOUND_BLOCKS];
                for (int w = 0; w < windows; w++) {
                    int a = w <= maxLag ? w : w - maxLag;
                    int start = w <= maxLag ? 0 : a;
                    int m = n - a;
                    for (int b = 0; b <= BOUND_BLOCKS; b++) {
                        edge[w * (BOUND_BLOCKS + 1) + b] = start + (int) ((long) b * m / BOUND_BLOCKS);
                    }
                    for (int b = 0; b < BOUND_BLOCKS; b++) {
                        int e = w * (BOUND_BLOCKS + 1) + b;
                        rootWidth[w * BOUND_BLOCKS + b] = Math.sqrt(edge[e + 1] - edge[e]);
                    }
                }
            }
        }

        /** The block sums of every head and tail window of one series (see {@link #bound}). */
        static double[] boundOf(Series x, BlockLayout layout) {
            int maxLag = layout.maxLag;
            double[] out = new double[(2 * maxLag + 1) * BOUND_BLOCKS];
            double[] prefix = x.prefix;
            for (int w = 0; w <= 2 * maxLag; w++) {
                int e = w * (BOUND_BLOCKS + 1);
                int m = layout.edge[e + BOUND_BLOCKS] - layout.edge[e]; // the window's length
                double s = x.windowSum[w];
                double v = x.windowVar[w];
                int base = w * BOUND_BLOCKS;
                if (m < BOUND_BLOCKS || x.windowConstant[w]) {
                    java.util.Arrays.fill(out, base, base + BOUND_BLOCKS, Double.NaN);
                    continue;
                }
                double mean = s / m;
                double sd = Math.sqrt(v) / m;
                for (int b = 0; b < BOUND_BLOCKS; b++) {
                    int from = layout.edge[e + b];
                    int to = layout.edge[e + b + 1];
                    double blockSum = ((prefix[to] - prefix[from]) - (to - from) * mean) / sd;
                    out[base + b] = blockSum / layout.rootWidth[base + b];
                }
            }
            return out;
        }

        /** The block sums of series {@code i} (see {@link #bound}), null where it has none; for tests. */
        double[] boundOf(int i) {
            return bound[i];
        }

        private Series series(int i, int n) {
            if (uniformLength()) {
                return series[i];
            }
            return other.computeIfAbsent(((long) i << 32) | n, k -> new Series(values(i, n)));
        }

        @Override
        public double distance(int i, int j) {
            int ni = sizeOf(i);
            int nj = sizeOf(j);
            if (ni == 0 || nj == 0) {
                return ni == 0 && nj == 0 ? 0.0 : 1.0;
            }
            int n = uniformLength() ? length() : TimeAxis.commonLength(ni, nj);
            return ComparatorDoubleCorrelation.distance(series(i, n), series(j, n), kernels);
        }

        /**
         * Boxes of the block sums (see {@link #bound}): per window and block the least and the
         * largest value over the group; the distance of a point to a box bounds its distance to
         * every point inside, so a lag ruled out for the box is ruled out for every member.
         */
        @Override
        public GroupBounds groupBounds() {
            if (!uniformLength() || size() < 64) {
                return null;
            }
            for (int i = 0; i < size(); i++) {
                if (bound[i] == null || series[i].constant) {
                    return null;
                }
            }
            return new GroupBounds() {
                /**
                 * A group of one: its box is its own block sums, read from {@link #bound} where
                 * needed; a box of its own is made only when the group gains a second member
                 * (most trajectories join a group at once, and their summaries are dropped).
                 */
                record One(int i) {
                }

                @Override
                public Object summary(int i) {
                    return new One(i);
                }

                /** The least block sums of the group {@code s} (a box's lows, or the one member's sums). */
                private double[] lows(Object s) {
                    return s instanceof One one ? bound[one.i()] : ((double[][]) s)[0];
                }

                /** The largest block sums of the group {@code s}. */
                private double[] highs(Object s) {
                    return s instanceof One one ? bound[one.i()] : ((double[][]) s)[1];
                }

                @Override
                public Object merge(Object into, Object other) {
                    double[][] a = into instanceof One ? new double[][] {lows(into).clone(), highs(into).clone()}
                            : (double[][]) into;
                    double[] olo = lows(other);
                    double[] ohi = highs(other);
                    for (int k = 0; k < a[0].length; k++) {
                        // NaN (a constant window) spreads: such a box rules nothing out
                        a[0][k] = Math.min(a[0][k], olo[k]);
                        a[1][k] = Math.max(a[1][k], ohi[k]);
                    }
                    return a;
                }

                @Override
                public boolean mayBeWithin(int i, Object summary, double threshold) {
                    if (threshold >= 1.0) {
                        return true;
                    }
                    double[] lo = lows(summary);
                    double[] hi = highs(summary);
                    double[] bx = bound[i];
                    int n = length();
                    for (int lag = -maxLag; lag <= maxLag; lag++) {
                        int m = n - Math.abs(lag);
                        int ox = xWindow[lag + maxLag];
                        int oy = yWindow[lag + maxLag];
                        double limit = 2.0 * m * (threshold + 1e-9);
                        double lb = 0;
                        int b = 0;
                        for (; b < BOUND_BLOCKS; b++) {
                            double v = bx[ox + b];
                            double l = lo[oy + b];
                            double h = hi[oy + b];
                            if (Double.isNaN(v) || Double.isNaN(l) || Double.isNaN(h)) {
                                return true;
                            }
                            double d = Math.max(0.0, Math.max(l - v, v - h)); // no branch: coin tosses on noise
                            lb += d * d;
                            if (lb > limit) {
                                break;
                            }
                        }
                        if (b == BOUND_BLOCKS) {
                            return true;
                        }
                    }
                    return false;
                }
            };
        }

        /**
         * Exact: a lag can bring the distance to {@code t} only if its correlation reaches 1 − t;
         * the correlation of z-normalised windows is {@code 1 − ‖x̂ − ŷ‖² / 2m}, and the block
         * sums bound {@code ‖x̂ − ŷ‖²} from below (piecewise aggregate approximation), so a lag whose
         * bound stays under 1 − t is passed over; where every lag is, the pair is not within t.
         * Otherwise the exact distance decides.
         */
        @Override
        public boolean within(int i, int j, double threshold) {
            if (uniformLength() && bound[i] != null && bound[j] != null && threshold < 1.0
                    && !series[i].constant && !series[j].constant) {
                int n = length();
                double need = 1.0 - threshold;
                double[] bx = bound[i];
                double[] by = bound[j];
                boolean possible = false;
                for (int lag = -maxLag; lag <= maxLag && !possible; lag++) {
                    int m = n - Math.abs(lag);
                    int ox = xWindow[lag + maxLag];
                    int oy = yWindow[lag + maxLag];
                    if (Double.isNaN(bx[ox]) || Double.isNaN(by[oy])) {
                        possible = true;
                        break;
                    }
                    // the lag is possible while 1 − lb/2m ≥ 1 − t, i.e. lb ≤ 2m·t; partial sums of
                    // the bound only grow, so the lag is ruled out as soon as one passes that
                    double limit = 2.0 * m * (1.0 - need + 1e-9);
                    double lb = 0;
                    int b = 0;
                    for (; b < BOUND_BLOCKS; b++) {
                        double d = bx[ox + b] - by[oy + b];
                        lb += d * d;
                        if (lb > limit) {
                            break;
                        }
                    }
                    possible = b == BOUND_BLOCKS;
                }
                if (!possible) {
                    return false;
                }
                return ComparatorDoubleCorrelation.within(series[i], series[j], threshold, kernels);
            }
            return distance(i, j) <= threshold;
        }
    }
}
