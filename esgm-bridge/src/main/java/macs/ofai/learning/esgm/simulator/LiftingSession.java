package macs.ofai.learning.esgm.simulator;

import java.util.Random;

import macs.ofai.learning.data.types.ColorBlob;
import macs.ofai.learning.data.types.Index;
import macs.ofai.learning.data.types.Point2dFeature;
import macs.ofai.learning.esgm.BehaviourState;
import macs.ofai.learning.esgm.DataStructureConverter;

/**
 * A scripted experiment: a robot applies its behaviour "lift" to a row of objects, some liftable
 * (small green boxes), some not (large red ones), and perceives the results.
 *
 * <p>Streams, one frame every {@code period} ms for each (the pre-application cues are the
 * object's colour blob and class; the outcome shows in height, force and the blob's position):
 * <ul>
 * <li>"behaviour state" (BehaviourState): "lift" active during each application;</li>
 * <li>"gripper height" (Double, m): 0.05 at rest; rises to 0.30 while lifting a liftable object and
 *     stays up until the next application nears; stays at 0.05 for a heavy one;</li>
 * <li>"gripper force" (Double, N): about 2 while lifting a liftable object, 8 while straining at a
 *     heavy one, 0 otherwise;</li>
 * <li>"object blob" (ColorBlob): the object in the camera image; green and small (liftable) or
 *     red and large; moves up in the image when lifted;</li>
 * <li>"object class" (Index): 1 for a box that can be lifted, 2 for a heavy one;</li>
 * <li>"gripper tip" (Point2dFeature): the tip's image feature, moving up when lifted;</li>
 * <li>"contact" (Boolean): the gripper's contact switch, closed during the application.</li>
 * </ul>
 * Every value carries small Gaussian noise from a seeded generator, so a session is reproducible.
 * Application i begins at {@code start + idle + i (length + idle)}, rounded to the frame grid.
 */
public final class LiftingSession {

    /** The behaviour applied. */
    public static final String BEHAVIOUR = "lift";
    /** The stream of the behaviour state. */
    public static final String BEHAVIOUR_STATE = "behaviour state";
    public static final String LIFTED = "lifted";
    public static final String NOT_LIFTED = "not lifted";

    private long start = 1000;
    private long period = 20;
    private long idle = 800;
    private long length = 600;
    private long seed = 1;

    /** The stamp of the first frame (ms). */
    public LiftingSession start(long start) {
        this.start = start;
        return this;
    }

    /** Milliseconds between frames. */
    public LiftingSession period(long period) {
        if (period <= 0) {
            throw new IllegalArgumentException("period must be > 0");
        }
        this.period = period;
        return this;
    }

    /** Milliseconds of rest before, between and after the applications. */
    public LiftingSession idle(long idle) {
        this.idle = idle;
        return this;
    }

    /** Milliseconds each application lasts. */
    public LiftingSession length(long length) {
        this.length = length;
        return this;
    }

    public LiftingSession seed(long seed) {
        this.seed = seed;
        return this;
    }

    /**
     * The script of one application per entry of {@code liftable}: true = the object can be
     * lifted.
     */
    public SimulationScript script(boolean... liftable) {
        DataStructureConverter c = new DataStructureConverter();
        Random rnd = new Random(seed);
        SimulationScript.Builder b = new SimulationScript.Builder()
                .stream(BEHAVIOUR_STATE, "BehaviourState")
                .stream("gripper height", "Double")
                .stream("gripper force", "Double")
                .stream("object blob", "ColorBlob")
                .stream("object class", "Index")
                .stream("gripper tip", "Point2dFeature")
                .stream("contact", "Boolean");
        int n = liftable.length;
        long[] begin = new long[n];
        long[] end = new long[n];
        for (int i = 0; i < n; i++) {
            begin[i] = grid(start + idle + i * (length + idle));
            end[i] = grid(begin[i] + length) - period;
        }
        long last = grid(start + idle + n * (length + idle));
        for (int i = 0; i < n; i++) {
            b.application(BEHAVIOUR, begin[i], end[i], liftable[i] ? LIFTED : NOT_LIFTED);
        }
        for (long t = start; t <= last; t += period) {
            // The object in front of the robot: the one of the current or next application.
            int obj = 0;
            while (obj < n - 1 && t > end[obj] + idle / 2) {
                obj++;
            }
            boolean active = n > 0 && t >= begin[obj] && t <= end[obj];
            boolean canLift = n > 0 && liftable[obj];
            boolean held = n > 0 && canLift && t >= begin[obj] && t <= end[obj] + idle / 2;
            double progress = active ? (double) (t - begin[obj]) / Math.max(1, end[obj] - begin[obj]) : (held ? 1 : 0);
            double lift = held ? 0.25 * Math.min(1.0, 2 * progress) : 0.0;

            b.frame(BEHAVIOUR_STATE, t, c.toFrame(new BehaviourState(BEHAVIOUR, active)));
            b.frame("gripper height", t, c.toFrame(round(0.05 + lift + 0.002 * rnd.nextGaussian())));
            double force = active ? (canLift ? 2.0 : 8.0) : 0.0;
            b.frame("gripper force", t, c.toFrame(round(force + 0.05 * rnd.nextGaussian())));
            double blobY = 300 - 400 * lift + rnd.nextGaussian();
            ColorBlob blob = canLift
                    ? new ColorBlob(round(320 + rnd.nextGaussian()), round(blobY), round(200 + 3 * rnd.nextGaussian()), 30, 200, 40)
                    : new ColorBlob(round(320 + rnd.nextGaussian()), round(blobY), round(900 + 3 * rnd.nextGaussian()), 200, 30, 30);
            b.frame("object blob", t, c.toFrame(blob));
            b.frame("object class", t, c.toFrame(new Index(canLift ? 1 : 2)));
            b.frame("gripper tip", t, c.toFrame(new Point2dFeature(round(300 + rnd.nextGaussian()),
                    round(280 - 400 * lift + rnd.nextGaussian()), 4.0, round(0.1 * rnd.nextGaussian()))));
            b.frame("contact", t, c.toFrame(active));
        }
        return b.build();
    }

    /**
     * Outcomes written as digits, as the simulator's --outcomes takes them: '1' a liftable object,
     * '0' a heavy one ("10110010").
     *
     * @throws IllegalArgumentException for any other character
     */
    public static boolean[] parseOutcomes(String digits) {
        boolean[] out = new boolean[digits.length()];
        for (int i = 0; i < out.length; i++) {
            char c = digits.charAt(i);
            if (c != '0' && c != '1') {
                throw new IllegalArgumentException("outcomes are 0 and 1 (1 = liftable), not '" + c + "'");
            }
            out[i] = c == '1';
        }
        return out;
    }

    private long grid(long t) {
        return start + ((t - start) / period) * period;
    }

    /** Four decimals: readable scripts, and values that survive any text form unchanged. */
    private static double round(double d) {
        return Math.round(d * 1e4) / 1e4;
    }
}
