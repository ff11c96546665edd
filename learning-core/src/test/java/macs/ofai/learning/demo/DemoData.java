package macs.ofai.learning.demo;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.data.types.Action;
import macs.ofai.learning.data.types.Index;

/**
 * The test-ApplicationSpace "Action A" of spec section 5.1 (DESIGN 8), designed so that
 * partitioning it with Part POST gives spec figure 3's clusters and figure 5's two DSGs.
 *
 * <p>Four TrajectorySets ts00–ts03, 20 samples 100 ms apart (0–1900 ms), application from 500 to
 * 1500 ms. Post-application phase (stamps ≥ 500 ms, 15 samples):
 * <ul>
 * <li>"Action A" (Action): "Action A" during the application, "idle" before and after — the same
 *     in every set (one cluster);</li>
 * <li>"Channel A" (Double): one hump shape at amplitude 3, 2, 1, 1 (with per-mille noise): area
 *     separates ts00 | ts01 | ts02+ts03, correlation sees one shape;</li>
 * <li>"Channel B" (Double): a rising ramp in ts00–ts02, a falling one in ts03: both comparators
 *     separate ts03;</li>
 * <li>"Index Channel" (Index): 4 in ts00, ts01 and 7 in ts02, ts03.</li>
 * </ul>
 */
public final class DemoData {
    /** The space's ID. */
    public static final String SPACE = "Action A";
    public static final long STEP = 100;
    public static final int SAMPLES = 20;
    public static final long BEGIN = 500;
    public static final long END = 1500;

    private DemoData() {
    }

    /** The module "demo" holding the space. */
    public static ApplicationSpacesModule module() {
        ApplicationSpacesModule m = new ApplicationSpacesModule("demo");
        m.addApplicationSpace(actionA());
        return m;
    }

    /** The space "Action A". */
    public static ApplicationSpace actionA() {
        ApplicationSpace space = new ApplicationSpace(SPACE);
        double[] amplitude = {3, 2, 1, 1};
        boolean[] rising = {true, true, true, false};
        int[] index = {4, 4, 7, 7};
        for (int s = 0; s < 4; s++) {
            TrajectorySet set = new TrajectorySet(String.format("ts%02d", s));
            GenericTrajectory<Action> action = new GenericTrajectory<>("Action A", Action.class);
            GenericTrajectory<Double> a = new GenericTrajectory<>("Channel A", Double.class);
            GenericTrajectory<Double> b = new GenericTrajectory<>("Channel B", Double.class);
            GenericTrajectory<Index> ix = new GenericTrajectory<>("Index Channel", Index.class);
            for (int i = 0; i < SAMPLES; i++) {
                long t = i * STEP;
                boolean during = t >= BEGIN && t <= END;
                action.add(t, new Action(during ? "Action A" : "idle"));
                // a hump over the application, zero-based before it; a small deterministic wobble
                double phase = Math.max(0, Math.min(1, (t - BEGIN) / (double) (END - BEGIN)));
                double hump = t < BEGIN ? 0.1 : 0.2 + Math.sin(Math.PI * phase);
                double wobble = 1 + 0.002 * Math.sin(7.0 * i + s);
                a.addDouble(t, round(amplitude[s] * hump * wobble));
                double ramp = t < BEGIN ? 0.5 : (rising[s] ? 0.5 + phase : 1.5 - phase);
                b.addDouble(t, round(ramp * (1 + 0.002 * Math.cos(5.0 * i + s))));
                ix.add(t, new Index(t < BEGIN ? 0 : index[s]));
            }
            set.add(action);
            set.add(a);
            set.add(b);
            set.add(ix);
            set.setBeginOfApplication(BEGIN);
            set.setEndOfApplication(END);
            space.addTrajectorySet(set);
        }
        return space;
    }

    /**
     * Writes the demo module into the folder given (the repository keeps it at
     * demo/applicationSpacesModules/demo).
     */
    public static void main(String[] args) throws java.io.IOException {
        if (args.length != 1) {
            System.err.println("usage: DemoData <folder>");
            System.exit(2);
        }
        macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleWriterFactory
                .getWriter(macs.ofai.learning.io.MediaType.FILESYSTEM).write(module(), args[0]);
    }

    /** Four decimals, so that the stored files stay readable. */
    private static double round(double v) {
        return Math.round(v * 10000.0) / 10000.0;
    }
}
