package macs.ofai.learning.comparison;

/**
 * Cross sums of two real series over a window of lags by the fast Fourier transform: O(N log N)
 * for a transform of size N (the next power of two of at least {@code n + maxLag}) instead of
 * O(n · lags). Real transforms of size N are done as complex ones of size N/2 (even samples as
 * real parts, odd ones as imaginary parts); the complex transform is radix 2, depth first, so
 * that all but the top few passes run inside the cache.
 *
 * <p>Accuracy: each cross sum is off by at most about {@code ε·log₂N·‖x‖·‖y‖} (ε = 2⁻⁵³) from the
 * exact one, against {@code ε·n/8·‖x‖·‖y‖} for the direct sum.
 */
final class Fft {
    /** Blocks of at most this many complex points are transformed inside the cache. */
    private static final int IN_CACHE = 1 << 12;

    private Fft() {
    }

    /** The transform size for series of length {@code n} and lags up to {@code maxLag}. */
    static int size(int n, int maxLag) {
        long need = Math.max(4L, (long) n + maxLag);
        long size = Long.highestOneBit(need - 1) << 1;
        if (size > 1 << 30) {
            throw new IllegalArgumentException("series of " + n + " samples are too long for one transform");
        }
        return (int) size;
    }

    /**
     * The spectrum {@code X[k] = Σ_p x[p]·e^{−2πi·pk/N}}, {@code k = 0 … N/2}, of {@code x}
     * zero-padded to {@code N}: re and im interleaved, {@code N + 2} values.
     */
    static double[] spectrum(double[] x, int size) {
        int m = size / 2;
        double[] re = new double[m];
        double[] im = new double[m];
        for (int j = 0; j < m; j++) {
            int p = 2 * j;
            re[j] = p < x.length ? x[p] : 0.0;
            im[j] = p + 1 < x.length ? x[p + 1] : 0.0;
        }
        Table t = table(size);
        transform(re, im, false, t);
        double[] out = new double[size + 2];
        for (int k = 0; k <= m; k++) {
            int a = k % m;
            int b = (m - k) % m;
            // even and odd parts: E = (Z[k] + conj Z[m−k]) / 2, O = (Z[k] − conj Z[m−k]) / 2i
            double er = 0.5 * (re[a] + re[b]);
            double ei = 0.5 * (im[a] - im[b]);
            double or = 0.5 * (im[a] + im[b]);
            double oi = -0.5 * (re[a] - re[b]);
            // W^k = e^{−2πik/N}
            double wr = k < m ? t.cos[m + k] : -1.0;
            double wi = k < m ? -t.sin[m + k] : 0.0;
            out[2 * k] = er + (wr * or - wi * oi);
            out[2 * k + 1] = ei + (wr * oi + wi * or);
        }
        return out;
    }

    /**
     * The cross sums {@code cross[maxLag + L] = Σ_p x[p]·y[p+L]}, {@code |L| ≤ maxLag}, from the
     * spectra of x and y (of one {@code size}, at least {@code n + maxLag}).
     */
    static void crossSums(double[] sx, double[] sy, int size, int maxLag, double[] cross) {
        int m = size / 2;
        Table t = table(size);
        // P = conj(X)·Y; its inverse transform is real: fold it into a complex one of size m
        double[] re = new double[m];
        double[] im = new double[m];
        for (int k = 0; k < m; k++) {
            int b = m - k;
            double pr = sx[2 * k] * sy[2 * k] + sx[2 * k + 1] * sy[2 * k + 1];
            double pi = sx[2 * k] * sy[2 * k + 1] - sx[2 * k + 1] * sy[2 * k];
            // conj(P[m−k])
            double qr = sx[2 * b] * sy[2 * b] + sx[2 * b + 1] * sy[2 * b + 1];
            double qi = -(sx[2 * b] * sy[2 * b + 1] - sx[2 * b + 1] * sy[2 * b]);
            // even samples' spectrum A = P[k] + P[k+m] and odd ones' B = (P[k] − P[k+m])·W^{−k},
            // W = e^{−πi/m}, where P[k+m] = conj P[m−k]
            double er = pr + qr;
            double ei = pi + qi;
            double dr = pr - qr;
            double di = pi - qi;
            // W^{−k} = e^{2πik/N}
            double wr = t.cos[m + k];
            double wi = t.sin[m + k];
            double or = dr * wr - di * wi;
            double oi = dr * wi + di * wr;
            // Z = A + i·B
            re[k] = er - oi;
            im[k] = ei + or;
        }
        transform(re, im, true, t);
        double scale = 1.0 / size;
        // z[j] = r[2j] + i·r[2j+1]
        for (int lag = 0; lag <= maxLag; lag++) {
            cross[maxLag + lag] = scale * ((lag & 1) == 0 ? re[lag >> 1] : im[lag >> 1]);
        }
        for (int a = 1; a <= maxLag; a++) {
            int r = size - a;
            cross[maxLag - a] = scale * ((r & 1) == 0 ? re[r >> 1] : im[r >> 1]);
        }
    }

    /**
     * The twiddles of transforms of size N, level by level so that every pass reads them in
     * order: {@code cos[h + k] = cos(πk/h)} and {@code sin[h + k] = sin(πk/h)} for
     * {@code h = 1, 2, 4, … N/2} and {@code k < h} (the butterflies of span 2h; the top level,
     * h = N/2, serves the real-to-complex step).
     */
    record Table(int size, double[] cos, double[] sin) { }

    /** Tables up to this size are kept; the largest other one is kept softly. */
    private static final int KEPT_TABLE = 1 << 20;
    private static final java.util.concurrent.ConcurrentHashMap<Integer, Table> TABLES = new java.util.concurrent.ConcurrentHashMap<>();
    private static volatile java.lang.ref.SoftReference<Table> large = new java.lang.ref.SoftReference<>(null);

    static Table table(int size) {
        Table t = size <= KEPT_TABLE ? TABLES.get(size) : large.get();
        if (t != null && t.size() == size) {
            return t;
        }
        t = newTable(size);
        if (size <= KEPT_TABLE) {
            TABLES.putIfAbsent(size, t);
        } else {
            large = new java.lang.ref.SoftReference<>(t);
        }
        return t;
    }

    private static Table newTable(int size) {
        int top = Math.max(1, size / 2);
        double[] cos = new double[Math.max(2, size)];
        double[] sin = new double[Math.max(2, size)];
        // the top level, angles πk/top in [0, π): computed on [0, π/4], the rest by symmetry
        for (int k = 0; 8L * k <= 2L * top; k++) {
            double angle = Math.PI * k / top;
            cos[top + k] = Math.cos(angle);
            sin[top + k] = Math.sin(angle);
        }
        for (int k = 0; 8L * k <= 2L * top; k++) {
            int j = top / 2 - k; // π/2 − θ
            if (top >= 2 && j >= 0 && j < top) {
                cos[top + j] = sin[top + k];
                sin[top + j] = cos[top + k];
            }
        }
        for (int k = 1; 2 * k < top; k++) {
            int j = top - k; // π − θ
            cos[top + j] = -cos[top + k];
            sin[top + j] = sin[top + k];
        }
        // the lower levels: every (top/h)-th entry of the top one
        for (int h = top / 2; h >= 1; h /= 2) {
            int step = top / h;
            for (int k = 0; k < h; k++) {
                cos[h + k] = cos[top + k * step];
                sin[h + k] = sin[top + k * step];
            }
        }
        return new Table(size, cos, sin);
    }

    /**
     * The unscaled complex transform in place of size {@code re.length} = N/2 for the table of
     * size N: forward ({@code e^{−2πi…}}) or inverse.
     */
    static void transform(double[] re, double[] im, boolean inverse, Table t) {
        int n = re.length;
        if (Integer.bitCount(n) != 1 || t.size() != 2 * n) {
            throw new IllegalArgumentException("transform size " + n + " is not a power of two or not half of " + t.size());
        }
        int bits = Integer.numberOfTrailingZeros(n);
        for (int i = 0; i < n; i++) {
            int j = bits == 0 ? 0 : Integer.reverse(i) >>> (32 - bits);
            if (j > i) {
                double x = re[i];
                re[i] = re[j];
                re[j] = x;
                x = im[i];
                im[i] = im[j];
                im[j] = x;
            }
        }
        block(re, im, 0, n, t.cos(), t.sin(), inverse ? 1.0 : -1.0);
    }

    /** Transforms the bit-reversed block {@code [from, from+len)} of a transform of size n. */
    private static void block(double[] re, double[] im, int from, int len, double[] cos, double[] sin,
                              double sign) {
        if (len > IN_CACHE) {
            int half = len / 2;
            block(re, im, from, half, cos, sin, sign);
            block(re, im, from + half, half, cos, sin, sign);
            pass(re, im, from, len, cos, sin, sign);
            return;
        }
        int end = from + len;
        for (int span = 2; span <= len; span <<= 1) {
            int half = span / 2;
            // one twiddle for all butterflies of its position in the block
            for (int k = 0; k < half; k++) {
                double wr = cos[half + k];
                double wi = sign * sin[half + k];
                for (int a = from + k; a < end; a += span) {
                    int b = a + half;
                    double tr = wr * re[b] - wi * im[b];
                    double ti = wr * im[b] + wi * re[b];
                    re[b] = re[a] - tr;
                    im[b] = im[a] - ti;
                    re[a] += tr;
                    im[a] += ti;
                }
            }
        }
    }

    /**
     * The butterflies that join the two halves of {@code [start, start+span)}; the twiddle
     * {@code e^{±2πik/span}} is entry {@code span/2 + k} of the table.
     */
    private static void pass(double[] re, double[] im, int start, int span, double[] cos, double[] sin,
                             double sign) {
        int half = span / 2;
        for (int k = 0; k < half; k++) {
            double wr = cos[half + k];
            double wi = sign * sin[half + k];
            int a = start + k;
            int b = a + half;
            double tr = wr * re[b] - wi * im[b];
            double ti = wr * im[b] + wi * re[b];
            re[b] = re[a] - tr;
            im[b] = im[a] - ti;
            re[a] += tr;
            im[a] += ti;
        }
    }
}
