package macs.ofai.learning.comparison;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.concurrent.ConcurrentHashMap;

import macs.ofai.learning.data.internal.TrajectoryArrays;
import macs.ofai.learning.data.GenericTrajectory;

/**
 * Base of comparators for categorical data (Index, Action): the fraction of the positions of the
 * common time axis at which the two trajectories differ (nearest-sample alignment, DESIGN 4).
 *
 * <p>The batch form codes every value as an integer once and counts differing codes, stopping as
 * soon as the count proves the distance above the threshold.
 *
 * @param <T> the data type, compared with {@link Object#equals}
 */
public abstract class CategoricalComparator<T> extends PointwiseComparator<T> {

    /** 0 where the two values are equal, 1 where they differ. */
    @Override
    protected final double sampleDistance(T a, T b) {
        return Objects.equals(a, b) ? 0.0 : 1.0;
    }

    @Override
    public DistanceBatch prepare(List<GenericTrajectory<T>> trajectories) {
        return new CodedBatch<>(trajectories);
    }

    /** Trajectories coded as integers per value, aligned once per common length. */
    private static final class CodedBatch<T> implements DistanceBatch {
        private final List<GenericTrajectory<T>> ts;
        private final int[][] codes; // per trajectory, per sample
        private final boolean[] uniform;
        private final int dictionarySize;
        private final ConcurrentHashMap<Long, int[]> aligned = new ConcurrentHashMap<>();

        CodedBatch(List<GenericTrajectory<T>> trajectories) {
            ts = new ArrayList<>(trajectories);
            Map<Object, Integer> dictionary = new HashMap<>();
            codes = new int[ts.size()][];
            uniform = new boolean[ts.size()];
            for (int i = 0; i < ts.size(); i++) {
                GenericTrajectory<T> t = ts.get(i);
                int[] c = new int[t.size()];
                for (int k = 0; k < c.length; k++) {
                    c[k] = dictionary.computeIfAbsent(t.getData(k), x -> dictionary.size());
                }
                codes[i] = c;
                uniform[i] = TimeAxis.isUniform(TrajectoryArrays.times(t), t.size());
            }
            dictionarySize = dictionary.size();
        }

        @Override
        public int size() {
            return ts.size();
        }

        private int[] at(int i, int n) {
            if (codes[i].length == n && uniform[i]) {
                return codes[i];
            }
            return aligned.computeIfAbsent(((long) i << 32) | n, key -> {
                int[] idx = TimeAxis.nearest(ts.get(i), n);
                int[] out = new int[n];
                for (int k = 0; k < n; k++) {
                    out[k] = codes[i][idx[k]];
                }
                return out;
            });
        }

        private double count(int i, int j, int limit) {
            int ni = codes[i].length;
            int nj = codes[j].length;
            if (ni == 0 || nj == 0) {
                return ni == 0 && nj == 0 ? 0.0 : 1.0;
            }
            int n = TimeAxis.commonLength(ni, nj);
            int[] a = at(i, n);
            int[] b = at(j, n);
            int differing = 0;
            for (int k = 0; k < n; k++) {
                if (a[k] != b[k] && ++differing > limit) {
                    return Double.POSITIVE_INFINITY;
                }
            }
            return (double) differing / n;
        }

        @Override
        public double distance(int i, int j) {
            return count(i, j, Integer.MAX_VALUE);
        }

        /**
         * Per position, the set of codes the group's members hold there (a bit mask, for up to 64
         * distinct values): a trajectory differs from every member at least where its code is not
         * in the set, so more such positions than the threshold allows rule the group out.
         */
        @Override
        public GroupBounds groupBounds() {
            if (codes.length < 64 || dictionarySize > 64) {
                return null;
            }
            int n = codes[0].length;
            for (int i = 0; i < codes.length; i++) {
                if (codes[i].length != n || n == 0 || !uniform[i]) {
                    return null;
                }
            }
            return new GroupBounds() {
                @Override
                public Object summary(int i) {
                    long[] m = new long[n];
                    for (int k = 0; k < n; k++) {
                        m[k] = 1L << codes[i][k];
                    }
                    return m;
                }

                @Override
                public Object merge(Object into, Object other) {
                    long[] a = (long[]) into;
                    long[] o = (long[]) other;
                    for (int k = 0; k < n; k++) {
                        a[k] |= o[k];
                    }
                    return a;
                }

                @Override
                public boolean mayBeWithin(int i, Object summary, double threshold) {
                    long[] m = (long[]) summary;
                    int[] c = codes[i];
                    long limit = (long) Math.floor(threshold * n) + 1;
                    int outside = 0;
                    for (int k = 0; k < n; k++) {
                        if ((m[k] & (1L << c[k])) == 0 && ++outside >= limit) {
                            // at least floor(t·n) + 1 differing positions: d > t for every member
                            return false;
                        }
                    }
                    return true;
                }
            };
        }

        @Override
        public boolean within(int i, int j, double threshold) {
            int n = TimeAxis.commonLength(codes[i].length, codes[j].length);
            // differing / n <= t needs differing <= t·n; one more than that proves it false
            long limit = (long) Math.floor(threshold * n) + 1;
            return count(i, j, (int) Math.min(Integer.MAX_VALUE, limit)) <= threshold;
        }
    }
}
