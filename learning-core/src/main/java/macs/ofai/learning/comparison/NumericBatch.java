package macs.ofai.learning.comparison;

import java.util.List;
import java.util.concurrent.ConcurrentHashMap;

import macs.ofai.learning.data.GenericTrajectory;

/**
 * Numeric trajectories prepared for many comparisons: each resampled once per common length it is
 * compared at (DESIGN 4: the larger of the two lengths). Where all trajectories have one length —
 * the usual case — every trajectory is resampled exactly once, into one row-major matrix.
 */
abstract class NumericBatch implements DistanceBatch {
    private final List<GenericTrajectory<Double>> trajectories;
    private final int[] sizes;
    private final boolean uniformLength;
    private final int length;
    /** Rows of the common-length matrix, when {@link #uniformLength}. */
    final double[] matrix;
    private final ConcurrentHashMap<Long, double[]> resampled = new ConcurrentHashMap<>();

    NumericBatch(List<GenericTrajectory<Double>> trajectories) {
        this.trajectories = List.copyOf(trajectories);
        int n = this.trajectories.size();
        sizes = new int[n];
        int first = -1;
        boolean same = true;
        for (int i = 0; i < n; i++) {
            sizes[i] = this.trajectories.get(i).size();
            if (sizes[i] > 0) {
                if (first < 0) {
                    first = sizes[i];
                } else if (sizes[i] != first) {
                    same = false;
                }
            }
        }
        uniformLength = same;
        length = Math.max(first, 0);
        if (same && length > 0) {
            matrix = new double[n * length];
            for (int i = 0; i < n; i++) {
                if (sizes[i] > 0) {
                    System.arraycopy(TimeAxis.resample(this.trajectories.get(i), length), 0, matrix, i * length, length);
                }
            }
        } else {
            matrix = null;
        }
    }

    @Override
    public int size() {
        return sizes.length;
    }

    final int sizeOf(int i) {
        return sizes[i];
    }

    /** Whether every non-empty trajectory has the same length (then rows are in {@link #matrix}). */
    final boolean uniformLength() {
        return uniformLength;
    }

    final int length() {
        return length;
    }

    /** Trajectory {@code i} sampled at {@code n} points (not to be modified). */
    final double[] values(int i, int n) {
        return resampled.computeIfAbsent(((long) i << 32) | n, k -> TimeAxis.resample(trajectories.get(i), n));
    }
}
