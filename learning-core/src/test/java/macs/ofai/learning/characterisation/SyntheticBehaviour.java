package macs.ofai.learning.characterisation;

import java.util.Random;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.data.types.Index;

/**
 * Noisy synthetic recordings of a behaviour with two outcomes, generated from a fixed seed.
 *
 * <p>Each TrajectorySet "ts0000", "ts0001", … has a hidden outcome o ∈ {0, 1} (a fair coin), the
 * application beginning at 200 ms and ending at 300 ms, and channels:
 * <ul>
 * <li>"Cue" (Double): 15–25 samples 10 ms apart before 200 ms (count random), level + N(0, 1)
 *     noise, where the level is +0.5 for o = 1 and −0.5 for o = 0 when the outcome depends on
 *     the cue; otherwise ±0.5 by a second coin, independent of o; after 200 ms, noise.</li>
 * <li>"Distractor" (Double): N(0, 1) throughout.</li>
 * <li>"Outcome" (Double): noise before 200 ms; after it a ramp up (o = 1) or down (o = 0).</li>
 * <li>"Outcome Index" (Index): o at each post-application stamp, nothing before: the label a
 *     {@link LabelPartitioner} reads.</li>
 * </ul>
 */
final class SyntheticBehaviour {
    static final String CUE = "Cue";
    static final String DISTRACTOR = "Distractor";
    static final String OUTCOME = "Outcome";
    static final String LABEL = "Outcome Index";

    private SyntheticBehaviour() {
    }

    static ApplicationSpace generate(long seed, int sets, boolean outcomeDependsOnCue) {
        Random r = new Random(seed);
        ApplicationSpace space = new ApplicationSpace("synthetic");
        for (int i = 0; i < sets; i++) {
            int o = r.nextBoolean() ? 1 : 0;
            int cueSign = outcomeDependsOnCue ? o : (r.nextBoolean() ? 1 : 0);
            double level = cueSign == 1 ? 0.5 : -0.5;
            int pre = 15 + r.nextInt(11);
            long first = 200 - 10L * pre;
            GenericTrajectory<Double> cue = new GenericTrajectory<>(CUE, Double.class);
            GenericTrajectory<Double> distractor = new GenericTrajectory<>(DISTRACTOR, Double.class);
            GenericTrajectory<Double> outcome = new GenericTrajectory<>(OUTCOME, Double.class);
            GenericTrajectory<Index> label = new GenericTrajectory<>(LABEL, Index.class);
            for (long t = first; t < 400; t += 10) {
                boolean before = t < 200;
                cue.addDouble(t, (before ? level : 0.0) + r.nextGaussian());
                distractor.addDouble(t, r.nextGaussian());
                double ramp = before ? 0.0 : (o == 1 ? 1 : -1) * (t - 200) / 50.0;
                outcome.addDouble(t, ramp + 0.3 * r.nextGaussian());
                if (!before) {
                    label.add(t, new Index(o));
                }
            }
            TrajectorySet s = new TrajectorySet(String.format("ts%04d", i));
            s.add(cue);
            s.add(distractor);
            s.add(outcome);
            s.add(label);
            s.setBeginOfApplication(200);
            s.setEndOfApplication(300);
            space.addTrajectorySet(s);
        }
        return space;
    }
}
