package macs.ofai.learning.modules.it;

import java.util.Random;

import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.data.types.Index;

/** Synthetic TrajectorySets for the stream tests: deterministic in their ID. */
public final class TestSets {
    private TestSets() {
    }

    /** A set of {@code channels} Double channels and one Index channel of {@code samples} samples each. */
    public static TrajectorySet of(String id, int channels, int samples) {
        Random r = new Random(id.hashCode());
        TrajectorySet s = new TrajectorySet(id);
        long[] t = new long[samples];
        for (int i = 0; i < samples; i++) {
            t[i] = 100L * i;
        }
        for (int c = 0; c < channels; c++) {
            double[] v = new double[samples];
            for (int i = 0; i < samples; i++) {
                v[i] = Math.round(r.nextGaussian() * 1000) / 100.0;
            }
            s.add(GenericTrajectory.ofDoubles("channel " + c, t, v));
        }
        GenericTrajectory<Index> index = new GenericTrajectory<>("Index Channel", Index.class);
        for (int i = 0; i < samples; i++) {
            index.add(t[i], new Index(r.nextInt(3)));
        }
        s.add(index);
        s.setBeginOfApplication(t[samples / 4]);
        s.setEndOfApplication(t[samples / 2]);
        return s;
    }
}
