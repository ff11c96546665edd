package macs.ofai.robot.esgm;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

import macs.ofai.learning.data.types.ColorBlob;
import macs.ofai.learning.data.types.Index;
import macs.ofai.learning.esgm.BehaviourState;
import macs.ofai.robot.kurt2.AdcChannel;
import macs.ofai.robot.kurt2.Kurt2;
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
 * <table>
 * <caption>Stream name, ESGM entity, unit and source</caption>
 * <tr><th>stream</th><th>entity</th><th>value</th></tr>
 * <tr><td>behaviour state</td><td>BehaviourState</td><td>the active behaviour ("drive-forward",
 *     "turn", "back-off", "escape") and active = true while it runs; the last one (or "none") and
 *     false otherwise</td></tr>
 * <tr><td>odometry x, odometry y</td><td>Double</td><td>m, the driver's odometry from the encoder
 *     frames (from where the driver started)</td></tr>
 * <tr><td>odometry theta</td><td>Double</td><td>rad, counter-clockwise, not wrapped</td></tr>
 * <tr><td>wheel speed left, wheel speed right</td><td>Double</td><td>m/s, from the encoder ticks
 *     of the last period</td></tr>
 * <tr><td>motor current left, motor current right</td><td>Double</td><td>mA (ADC 12, 13)</td></tr>
 * <tr><td>bumpers</td><td>Index</td><td>the BUMPERC bits: 1 front, 2 back</td></tr>
 * <tr><td>IR back, IR right back, IR right, IR right front, IR left front, IR left, IR left
 *     back</td><td>Double</td><td>cm (Sharp GP2D12 conversion); nothing in reach reads as the far
 *     limit 53.4 cm, too near as the near limit 3.4 cm</td></tr>
 * <tr><td>ultrasound front</td><td>Double</td><td>cm; no echo reads as the far limit 122.6 cm,
 *     too near as the near limit 23.0 cm</td></tr>
 * <tr><td>tilt roll, tilt pitch</td><td>Double</td><td>rad (TILT_COMP)</td></tr>
 * <tr><td>camera blob</td><td>ColorBlob</td><td>the blob nearest the centre of the camera's image
 *     (pixels of a 160 × 120 image, and its colour; area 0 without one): only where the robot has a
 *     camera ({@link macs.ofai.robot.kurt2.world.Kurt2Camera} in a simulated world)</td></tr>
 * </table>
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

    /** A stream's name and the ESGM entity its frames carry. */
    public record Stream(String name, String entity) {
    }

    private static final List<Stream> STREAMS;
    private static final List<Stream> WITH_CAMERA;

    static {
        List<Stream> s = new ArrayList<>();
        s.add(new Stream(BEHAVIOUR_STATE, "BehaviourState"));
        for (String n : List.of(ODOMETRY_X, ODOMETRY_Y, ODOMETRY_THETA, WHEEL_SPEED_LEFT, WHEEL_SPEED_RIGHT, CURRENT_LEFT,
                CURRENT_RIGHT)) {
            s.add(new Stream(n, "Double"));
        }
        s.add(new Stream(BUMPERS, "Index"));
        s.add(new Stream(SAFETY_STOP, "Index"));
        for (AdcChannel c : AdcChannel.infrared()) {
            s.add(new Stream(infrared(c), "Double"));
        }
        s.add(new Stream(ULTRASOUND_FRONT, "Double"));
        s.add(new Stream(TILT_ROLL, "Double"));
        s.add(new Stream(TILT_PITCH, "Double"));
        STREAMS = Collections.unmodifiableList(new ArrayList<>(s));
        s.add(new Stream(CAMERA_BLOB, "ColorBlob"));
        WITH_CAMERA = Collections.unmodifiableList(s);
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

    /** The far limit of the infrared conversion, cm (raw 100). */
    public static final double IR_FAR_CM = Kurt2Protocol.infraredCm(100);
    /** The near limit of the infrared conversion, cm (raw 800). */
    public static final double IR_NEAR_CM = Kurt2Protocol.infraredCm(800);
    /** The far limit of the ultrasound conversion, cm (raw 1000). */
    public static final double ULTRASOUND_FAR_CM = Kurt2Protocol.ultrasoundCm(1000);
    /** The near limit of the ultrasound conversion, cm (raw 100). */
    public static final double ULTRASOUND_NEAR_CM = Kurt2Protocol.ultrasoundCm(100);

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
        Object[] v = new Object[all(camera != null).size()];
        int i = 0;
        String active = runner.activeBehaviour();
        if (active != null) {
            lastBehaviour[0] = active;
        }
        v[i++] = new BehaviourState(active != null ? active : lastBehaviour[0], active != null);
        Odometry.Pose p = base.pose();
        v[i++] = p.x();
        v[i++] = p.y();
        v[i++] = p.theta();
        long[] ticks = base.encoderTicks();
        double dt = PERIOD_MS / 1000.0;
        v[i++] = base.geometry().distance(ticks[0] - last[0]) / dt;
        v[i++] = base.geometry().distance(ticks[1] - last[1]) / dt;
        last[0] = ticks[0];
        last[1] = ticks[1];
        v[i++] = (double) Math.max(0, base.adc(AdcChannel.CURRENT_LEFT));
        v[i++] = (double) Math.max(0, base.adc(AdcChannel.CURRENT_RIGHT));
        Kurt2Sensor.Bumpers b = base.latest(Kurt2Sensor.Bumpers.class);
        v[i++] = new Index(b == null ? 0 : b.bumpers());
        v[i++] = new Index(runner.stopCode());
        for (AdcChannel c : AdcChannel.infrared()) {
            v[i++] = infraredCm(base.adc(c));
        }
        v[i++] = ultrasoundCm(base.adc(AdcChannel.ULTRASOUND_FRONT));
        Kurt2Sensor.Tilt t = base.latest(Kurt2Sensor.Tilt.class);
        v[i++] = t == null ? 0.0 : t.roll();
        v[i++] = t == null ? 0.0 : t.pitch();
        if (camera != null) {
            v[i++] = camera.get();
        }
        return v;
    }
}
