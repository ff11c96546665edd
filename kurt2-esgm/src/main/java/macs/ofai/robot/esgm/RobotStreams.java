package macs.ofai.robot.esgm;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

import macs.ofai.learning.data.types.ColorBlob;
import macs.ofai.learning.data.types.Index;
import macs.ofai.learning.esgm.BehaviourState;
import macs.ofai.robot.kurt2.AdcChannel;
import macs.ofai.robot.kurt2.Kurt2;
import macs.ofai.robot.kurt2.Kurt2Channels;
import macs.ofai.robot.kurt2.Kurt2Protocol;
import macs.ofai.robot.kurt2.Kurt2Sensor;
import macs.ofai.robot.kurt2.Odometry;
import macs.ofai.robot.kurt2.behaviour.BehaviourRunner;

/**
 * The streams the robot's ESGM offers and what each one's frames hold: one sample of the Kurt2
 * driver's readings and of the behaviour runner's state every {@value #PERIOD_MS} ms (ms stamps
 * of the driver's clock). The learning side knows nothing of the Kurt2: it sees named streams of
 * Doubles, an Index and a BehaviourState, as esgm-bridge/DATA-STRUCTURES.md defines them.
 *
 * <p>The streams are declared once, in {@link #all(boolean)}: name, ESGM entity, what the value is
 * and its unit, what the driver's own recording ({@code Kurt2Recording}, {@code Kurt2Channels})
 * holds of the same reading, the invalid-reading policy, and how a sample is taken. The sampling,
 * the ESGM's streams and the table in kurt2-esgm/README.md ({@link #table()},
 * {@code StreamTableTest}) all come from that declaration.
 *
 * <p>Range readings are reported clamped to the sensor's limits rather than left out, so that every
 * stream has a value in every sample (a TrajectorySet lacking a channel cannot be compared on it).
 */
public final class RobotStreams {
    /** Sampling period, ms. */
    public static final long PERIOD_MS = 20;
    /** The stream of the behaviour state. */
    public static final String BEHAVIOUR_STATE = "behaviour state";
    public static final String ODOMETRY_X = "odometry x";
    public static final String ODOMETRY_Y = "odometry y";
    public static final String ODOMETRY_THETA = "odometry theta";
    public static final String WHEEL_SPEED_LEFT = "wheel speed left";
    public static final String WHEEL_SPEED_RIGHT = "wheel speed right";
    public static final String CURRENT_LEFT = "motor current left";
    public static final String CURRENT_RIGHT = "motor current right";
    public static final String BUMPERS = "bumpers";
    /** The runner's own stop (BehaviourRunner.stopCode: 1 safety stop, 2 stall, 0 none) until the next behaviour. */
    public static final String SAFETY_STOP = "safety stop";
    public static final String ULTRASOUND_FRONT = "ultrasound front";
    public static final String TILT_ROLL = "tilt roll";
    public static final String TILT_PITCH = "tilt pitch";
    public static final String CAMERA_BLOB = "camera blob";
    /** The state before any behaviour ran. */
    public static final String NO_BEHAVIOUR = "none";

    /** The far limit of the infrared conversion, cm (raw 100). */
    public static final double IR_FAR_CM = Kurt2Protocol.infraredCm(100);
    /** The near limit of the infrared conversion, cm (raw 800). */
    public static final double IR_NEAR_CM = Kurt2Protocol.infraredCm(800);
    /** The far limit of the ultrasound conversion, cm (raw 1000). */
    public static final double ULTRASOUND_FAR_CM = Kurt2Protocol.ultrasoundCm(1000);
    /** The near limit of the ultrasound conversion, cm (raw 100). */
    public static final double ULTRASOUND_NEAR_CM = Kurt2Protocol.ultrasoundCm(100);

    /** What one sample is taken from: the driver, the runner, and the state kept between samples. */
    static final class Sampling {
        final Kurt2 base;
        final BehaviourRunner runner;
        final long[] last;
        final String[] lastBehaviour;
        final java.util.function.Supplier<ColorBlob> camera;
        private long[] ticks;
        private Odometry.Pose pose;

        Sampling(Kurt2 base, BehaviourRunner runner, long[] last, String[] lastBehaviour,
                java.util.function.Supplier<ColorBlob> camera) {
            this.base = base;
            this.runner = runner;
            this.last = last;
            this.lastBehaviour = lastBehaviour;
            this.camera = camera;
        }

        /** The odometry pose now, read once a sample (x, y and theta of one instant). */
        Odometry.Pose pose() {
            if (pose == null) {
                pose = base.pose();
            }
            return pose;
        }

        /** The encoder tick sums now, read once a sample. */
        long[] ticks() {
            if (ticks == null) {
                ticks = base.encoderTicks();
            }
            return ticks;
        }
    }

    /**
     * One stream, declared once.
     *
     * @param name    the stream's name (the trajectory ID the learning sees)
     * @param entity  the ESGM entity its frames carry (esgm-bridge/DATA-STRUCTURES.md)
     * @param value   what the value is, in which unit
     * @param direct  what the driver's own recording (Kurt2Channels) holds of the same reading, or "—"
     * @param invalid what an invalid or missing reading becomes here
     * @param sampler how a sample's value is taken
     */
    public record Stream(String name, String entity, String value, String direct, String invalid,
            java.util.function.Function<Sampling, Object> sampler) {
    }

    private static final String CLAMPED = "clamped to the limits (the driver's recording: left out, kept raw)";
    private static final List<Stream> STREAMS;
    private static final List<Stream> WITH_CAMERA;

    static {
        List<Stream> s = new ArrayList<>();
        s.add(new Stream(BEHAVIOUR_STATE, "BehaviourState", "the active behaviour (`drive-forward`, `turn`, `back-off`,"
                + " `escape`), active while it runs; the last one (or `none`), inactive otherwise", "—", "—", x -> {
                    String active = x.runner.activeBehaviour();
                    if (active != null) {
                        x.lastBehaviour[0] = active;
                    }
                    return new BehaviourState(active != null ? active : x.lastBehaviour[0], active != null);
                }));
        s.add(new Stream(ODOMETRY_X, "Double", "m, the driver's odometry (from where the driver started)",
                Kurt2Channels.ODOMETRY_X, "—", x -> x.pose().x()));
        s.add(new Stream(ODOMETRY_Y, "Double", "m, as odometry x", Kurt2Channels.ODOMETRY_Y, "—", x -> x.pose().y()));
        s.add(new Stream(ODOMETRY_THETA, "Double", "rad, counter-clockwise, not wrapped", Kurt2Channels.ODOMETRY_THETA, "—",
                x -> x.pose().theta()));
        s.add(new Stream(WHEEL_SPEED_LEFT, "Double", "m/s, from the encoder ticks of the last " + PERIOD_MS + " ms",
                Kurt2Channels.ENCODER_LEFT + " (ticks a frame)", "—",
                x -> x.base.geometry().distance(x.ticks()[0] - x.last[0]) / (PERIOD_MS / 1000.0)));
        s.add(new Stream(WHEEL_SPEED_RIGHT, "Double", "m/s, as the left", Kurt2Channels.ENCODER_RIGHT + " (ticks a frame)",
                "—", x -> x.base.geometry().distance(x.ticks()[1] - x.last[1]) / (PERIOD_MS / 1000.0)));
        s.add(new Stream(CURRENT_LEFT, "Double", "mA (ADC 12)", Kurt2Channels.CURRENT_LEFT, "below 0 reads 0",
                x -> (double) Math.max(0, x.base.adc(AdcChannel.CURRENT_LEFT))));
        s.add(new Stream(CURRENT_RIGHT, "Double", "mA (ADC 13)", Kurt2Channels.CURRENT_RIGHT, "below 0 reads 0",
                x -> (double) Math.max(0, x.base.adc(AdcChannel.CURRENT_RIGHT))));
        s.add(new Stream(BUMPERS, "Index", "the BUMPERC bits: 1 front, 2 back", Kurt2Channels.BUMPERS + " (a Double)",
                "no frame yet: 0", x -> {
                    Kurt2Sensor.Bumpers b = x.base.latest(Kurt2Sensor.Bumpers.class);
                    return new Index(b == null ? 0 : b.bumpers());
                }));
        s.add(new Stream(SAFETY_STOP, "Index", "how the behaviour runner last stopped the base on its own, from then until"
                + " the next behaviour starts: 1 a safety stop (a bumper closed), 2 a stall, 0 neither", "—", "—",
                x -> new Index(x.runner.stopCode())));
        for (AdcChannel c : AdcChannel.infrared()) {
            s.add(new Stream(infrared(c), "Double", "cm (Sharp GP2D12, ADC " + c.number() + "); nothing in reach reads as "
                    + fixed(IR_FAR_CM) + ", too near as " + fixed(IR_NEAR_CM), Kurt2Channels.infrared(c.label()),
                    CLAMPED, x -> infraredCm(x.base.adc(c))));
        }
        s.add(new Stream(ULTRASOUND_FRONT, "Double", "cm; no echo reads as " + fixed(ULTRASOUND_FAR_CM) + ", too near as "
                + fixed(ULTRASOUND_NEAR_CM), Kurt2Channels.ULTRASOUND_FRONT, CLAMPED,
                x -> ultrasoundCm(x.base.adc(AdcChannel.ULTRASOUND_FRONT))));
        s.add(new Stream(TILT_ROLL, "Double", "rad (TILT_COMP)", Kurt2Channels.TILT_ROLL, "no frame yet: 0", x -> {
            Kurt2Sensor.Tilt t = x.base.latest(Kurt2Sensor.Tilt.class);
            return t == null ? 0.0 : t.roll();
        }));
        s.add(new Stream(TILT_PITCH, "Double", "rad (TILT_COMP)", Kurt2Channels.TILT_PITCH, "no frame yet: 0", x -> {
            Kurt2Sensor.Tilt t = x.base.latest(Kurt2Sensor.Tilt.class);
            return t == null ? 0.0 : t.pitch();
        }));
        STREAMS = Collections.unmodifiableList(new ArrayList<>(s));
        s.add(new Stream(CAMERA_BLOB, "ColorBlob", "the largest saturated blob of the camera's image (its centre in pixels"
                + " of a 160 × 120 image, its area and colour); only where the robot has a camera (Kurt2Camera in a"
                + " simulated world)", "—", "no blob: area 0", x -> x.camera.get()));
        WITH_CAMERA = Collections.unmodifiableList(s);
    }

    private static String fixed(double v) {
        return String.format(java.util.Locale.ROOT, "%.1f", v);
    }

    /** The README's table of the streams (kurt2-esgm/README.md between its stream-table markers). */
    public static String table() {
        StringBuilder b = new StringBuilder("| stream | entity | value | the driver's own recording | invalid reading |\n"
                + "|---|---|---|---|---|\n");
        for (Stream s : WITH_CAMERA) {
            b.append("| `").append(s.name()).append("` | ").append(s.entity()).append(" | ").append(s.value()).append(" | ")
                    .append(s.direct().equals("—") ? "—" : "`" + s.direct().replaceFirst(" \\(", "` (")
                            + (s.direct().contains(" (") ? "" : "`")).append(" | ").append(s.invalid()).append(" |\n");
        }
        return b.toString();
    }

    private RobotStreams() {
    }

    /** Every stream of a robot without a camera, in the order above. */
    public static List<Stream> all() {
        return STREAMS;
    }

    /** Every stream, in the order above; the camera's only where {@code camera} holds. */
    public static List<Stream> all(boolean camera) {
        return camera ? WITH_CAMERA : STREAMS;
    }

    /** "IR &lt;position&gt;" for an infrared ADC channel, e.g. "IR left front". */
    public static String infrared(AdcChannel c) {
        return "IR " + c.label();
    }


    /** An infrared raw value in cm, clamped to the conversion's limits (no frame yet: the far limit). */
    public static double infraredCm(int raw) {
        if (raw < 100) {
            return IR_FAR_CM;
        }
        return raw > 800 ? IR_NEAR_CM : Kurt2Protocol.infraredCm(raw);
    }

    /** An ultrasound raw value in cm, clamped to the conversion's limits (no frame yet: the far limit). */
    public static double ultrasoundCm(int raw) {
        if (raw < 0 || raw > 1000) {
            return ULTRASOUND_FAR_CM;
        }
        return raw < 100 ? ULTRASOUND_NEAR_CM : Kurt2Protocol.ultrasoundCm(raw);
    }

    /**
     * Samples the robot now: one value per stream, in the order of {@link #all(boolean)}.
     *
     * @param last   the encoder tick sums of the previous sample (updated here), for the wheel speeds
     * @param camera the camera's blob detection, or null where the robot has none
     */
    static Object[] sample(Kurt2 base, BehaviourRunner runner, long[] last, String[] lastBehaviour,
            java.util.function.Supplier<ColorBlob> camera) {
        List<Stream> all = all(camera != null);
        Sampling x = new Sampling(base, runner, last, lastBehaviour, camera);
        Object[] v = new Object[all.size()];
        for (int i = 0; i < v.length; i++) {
            v[i] = all.get(i).sampler().apply(x);
        }
        long[] ticks = x.ticks();
        last[0] = ticks[0];
        last[1] = ticks[1];
        return v;
    }
}
