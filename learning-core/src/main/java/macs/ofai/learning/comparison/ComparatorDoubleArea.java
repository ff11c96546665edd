package macs.ofai.learning.comparison;

import java.util.List;
import java.util.Objects;

import macs.ofai.learning.data.GenericTrajectory;

/**
 * Compares trajectories of {@link Double} by area (spec 2.4): the area between the two
 * trajectories relative to the discrete integral of the maximum of their absolute values,
 * {@code d = Σ|a−b| / Σ max(|a|,|b|)} over the common time axis (DESIGN 4), 0 where both are all
 * zero, and capped at 1 (trajectories of opposite sign can exceed it).
 *
 * <p>Scale matters: 2·s and s are at distance 0.5. O(n) a pair; where neither trajectory has a
 * negative value only {@code Σ|a−b|} is summed per pair (see {@link Kernels}). The batch form resamples each
 * trajectory once and stops summing as soon as {@code Σ|a−b|} exceeds
 * {@code t/(2−t)·(Σ|a|+Σ|b|)}, which proves {@code d > t} (see {@link #reach}; partial sums only
 * grow), and bounds whole clusters at once by boxes of block sums.
 */
public final class ComparatorDoubleArea implements Comparator<Double> {

    /**
     * Default threshold: 0.15, chosen on noisy synthetic behaviours (see ComparatorThresholdsTest):
     * sensor noise of a few per cent stays well below it, a change of amplitude by a third does not.
     */
    public static final double DEFAULT_THRESHOLD = 0.15;

    @Override
    public Class<Double> getType() {
        return Double.class;
    }

    @Override
    public String getName() {
        return "java.lang.Double-Area";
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
        double[] x = TimeAxis.resample(a, n);
        double[] y = TimeAxis.resample(b, n);
        Kernels k = Kernels.BEST;
        return k.area(x, 0, k.nonNegativeSum(x, 0, n), y, 0, k.nonNegativeSum(y, 0, n), n, Double.POSITIVE_INFINITY);
    }

    @Override
    public DistanceBatch prepare(List<GenericTrajectory<Double>> trajectories) {
        return new AreaBatch(trajectories, Kernels.BEST);
    }

    /**
     * The factor r with {@code d ≤ t ⇒ Σ|a−b| ≤ r·(Σ|a| + Σ|b|)}: since
     * {@code max(|a|,|b|) = (|a| + |b| + ||a|−|b||)/2} and {@code ||a|−|b|| ≤ |a−b|}, the
     * denominator is at most {@code (Σ|a| + Σ|b| + L1)/2}, so {@code L1 ≤ t·(Σ|a|+Σ|b|+L1)/2},
     * i.e. {@code L1 ≤ t/(2−t)·(Σ|a|+Σ|b|)}.
     */
    static double reach(double threshold) {
        return threshold / (2.0 - threshold);
    }

    static final class AreaBatch extends NumericBatch {
        private final double[] absSums;
        /** Per row of the matrix: Σ|x| where the row has no negative value, else −1. */
        private final double[] nonNegativeSums;
        private final Kernels kernels;

        /** The batch of {@code ts}, summing with {@code kernels}. */
        AreaBatch(List<GenericTrajectory<Double>> ts, Kernels kernels) {
            super(ts);
            this.kernels = kernels;
            absSums = new double[ts.size()];
            nonNegativeSums = new double[ts.size()];
            if (uniformLength()) {
                int n = length();
                for (int i = 0; i < ts.size(); i++) {
                    if (sizeOf(i) > 0) {
                        absSums[i] = kernels.sumAbs(matrix, i * n, n);
                        nonNegativeSums[i] = kernels.nonNegativeSum(matrix, i * n, n);
                    }
                }
            }
        }

        @Override
        public double distance(int i, int j) {
            return compute(i, j, Double.POSITIVE_INFINITY);
        }

        /**
         * Four rows at a time where the four and the column are non-empty rows of the matrix
         * without negative values (the {@code Σ|x−y|} formulation): {@link Kernels#l1Rows4} with
         * the column as {@code x} (the sum is symmetric to the bit: {@code |a−b| = |b−a|}), so a
         * column is read once for four rows; the others pair by pair. The bits of {@link #distance}
         * either way.
         */
        @Override
        public void distances(int iFrom, int iTo, int jFrom, int jTo, double[] out, int off) {
            int w = DistanceBatch.checkBlock(this, iFrom, iTo, jFrom, jTo, out, off);
            int i = iFrom;
            if (uniformLength()) {
                int n = length();
                double[] four = new double[4];
                while (i + 4 <= iTo) {
                    if (!(plain(i) && plain(i + 1) && plain(i + 2) && plain(i + 3))) {
                        row(i, iFrom, jFrom, jTo, out, off);
                        i++;
                        continue;
                    }
                    for (int j = jFrom; j < jTo; j++) {
                        int o = off + (i - iFrom) * w + (j - jFrom);
                        if (plain(j)) {
                            kernels.l1Rows4(matrix, j * n, matrix, i * n, (i + 1) * n, (i + 2) * n, (i + 3) * n, n, four, 0);
                            for (int q = 0; q < 4; q++) {
                                out[o + q * w] = Kernels.areaFromL1(four[q], nonNegativeSums[i + q], nonNegativeSums[j]);
                            }
                        } else {
                            for (int q = 0; q < 4; q++) {
                                out[o + q * w] = distance(i + q, j);
                            }
                        }
                    }
                    i += 4;
                }
            }
            for (; i < iTo; i++) {
                row(i, iFrom, jFrom, jTo, out, off);
            }
        }

        private void row(int i, int iFrom, int jFrom, int jTo, double[] out, int off) {
            int o = off + (i - iFrom) * (jTo - jFrom) - jFrom;
            for (int j = jFrom; j < jTo; j++) {
                out[o + j] = distance(i, j);
            }
        }

        /** Row {@code j} is non-empty and has no negative value (a uniform-length batch). */
        private boolean plain(int j) {
            return sizeOf(j) > 0 && nonNegativeSums[j] >= 0;
        }

        /**
         * Exact, with the early exit: {@code d ≤ t} needs {@code Σ|a−b| ≤ reach(t)·(Σ|a|+Σ|b|)}
         * (see {@link ComparatorDoubleArea#reach}), so the sum stops once it passes that. The
         * margin keeps the rounding of the three sums from ever deciding a case that is not
         * certain; a distance that is returned is the exact one.
         */
        @Override
        public boolean within(int i, int j, double threshold) {
            if (threshold >= 1.0) {
                return true;
            }
            return compute(i, j, exitAt(i, j, threshold)) <= threshold;
        }

        /** The bound on {@code Σ|a−b|} past which the pair is certainly not within {@code threshold}. */
        double exitAt(int i, int j, double threshold) {
            if (!uniformLength() || sizeOf(i) == 0 || sizeOf(j) == 0) {
                return Double.POSITIVE_INFINITY;
            }
            // relative rounding of a sum of n terms stays below n·2⁻⁵³; twice that, plus 1e-9, is the margin
            return reach(threshold) * (absSums[i] + absSums[j]) * (1 + 1e-9 + 2.3e-16 * length()) + Double.MIN_NORMAL;
        }

        /** Blocks of the group bound. */
        private static final int BLOCKS = 16;
        private double[][] blockSums;

        private double[] blockSums(int i) {
            double[][] all = blockSums;
            if (all == null) {
                int n = length();
                all = new double[size()][];
                for (int t = 0; t < size(); t++) {
                    double[] b = new double[BLOCKS];
                    for (int k = 0; k < BLOCKS; k++) {
                        int from = (int) ((long) k * n / BLOCKS);
                        int to = (int) ((long) (k + 1) * n / BLOCKS);
                        double sum = 0;
                        for (int x = from; x < to; x++) {
                            sum += matrix[t * n + x];
                        }
                        b[k] = sum;
                    }
                    all[t] = b;
                }
                blockSums = all;
            }
            return all[i];
        }

        /**
         * Boxes of block sums: {@code Σ|a−b| ≥ Σ_blocks |Σa − Σb|}, which is at least the distance
         * of a's block sums to the group's box, and {@code d ≤ t} needs
         * {@code Σ|a−b| ≤ reach(t)·(Σ|a| + Σ|b|)}; with the group's largest {@code Σ|b|} that rules a
         * whole group out at once.
         */
        @Override
        public GroupBounds groupBounds() {
            if (!uniformLength() || size() < 64 || length() < BLOCKS) {
                return null;
            }
            for (int i = 0; i < size(); i++) {
                if (sizeOf(i) == 0) {
                    return null;
                }
            }
            blockSums(0);
            // a box is one flat array, lows and highs interleaved block by block, then the largest
            // Σ|b|: clusters are scanned one after the other, and a test reads one short run of memory
            return new GroupBounds() {
                @Override
                public Object summary(int i) {
                    double[] b = blockSums(i);
                    double[] box = new double[2 * BLOCKS + 1];
                    for (int k = 0; k < BLOCKS; k++) {
                        box[2 * k] = b[k];
                        box[2 * k + 1] = b[k];
                    }
                    box[2 * BLOCKS] = absSums[i];
                    return box;
                }

                @Override
                public Object merge(Object into, Object other) {
                    double[] a = (double[]) into;
                    double[] o = (double[]) other;
                    for (int k = 0; k < BLOCKS; k++) {
                        a[2 * k] = Math.min(a[2 * k], o[2 * k]);
                        a[2 * k + 1] = Math.max(a[2 * k + 1], o[2 * k + 1]);
                    }
                    a[2 * BLOCKS] = Math.max(a[2 * BLOCKS], o[2 * BLOCKS]);
                    return a;
                }

                @Override
                public boolean mayBeWithin(int i, Object summary, double threshold) {
                    if (threshold >= 1.0) {
                        return true;
                    }
                    double[] box = (double[]) summary;
                    double[] b = blockSums(i);
                    double limit = reach(threshold) * (absSums[i] + box[2 * BLOCKS]) * (1 + 1e-9) + 1e-12;
                    double lb = 0;
                    for (int k = 0; k < BLOCKS; k++) {
                        double v = b[k];
                        double lo = box[2 * k];
                        double hi = box[2 * k + 1];
                        // the distance of v to [lo, hi], without branches: on noise they would be coin tosses
                        lb += Math.max(0.0, Math.max(lo - v, v - hi));
                        if (lb > limit) {
                            return false;
                        }
                    }
                    return true;
                }
            };
        }

        private double compute(int i, int j, double exitAt) {
            int ni = sizeOf(i);
            int nj = sizeOf(j);
            if (ni == 0 || nj == 0) {
                return ni == 0 && nj == 0 ? 0.0 : 1.0;
            }
            if (uniformLength()) {
                int n = length();
                return kernels.area(matrix, i * n, nonNegativeSums[i], matrix, j * n, nonNegativeSums[j], n, exitAt);
            }
            int n = TimeAxis.commonLength(ni, nj);
            double[] x = values(i, n);
            double[] y = values(j, n);
            return kernels.area(x, 0, kernels.nonNegativeSum(x, 0, n), y, 0, kernels.nonNegativeSum(y, 0, n), n, exitAt);
        }
    }
}
