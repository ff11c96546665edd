package macs.ofai.robot.kurt2;

import java.util.LinkedHashMap;
import java.util.Map;

import macs.ofai.learning.data.GenericTrajectory;

/**
 * The driver's recording of decoded readings into GenericTrajectories of Doubles, one per channel
 * ID of {@link Kurt2Channels}, each sample stamped in milliseconds at reception. A second sample of
 * a channel in the same millisecond is stamped one ms later, so stamps always increase. An invalid
 * infrared or ultrasound reading (raw outside its range) goes into the raw channel only.
 *
 * <p>Not thread-safe: the driver guards it.
 */
final class Kurt2Recording {
    private final Map<String, GenericTrajectory<Double>> trajectories = new LinkedHashMap<>();
    private boolean on = true;

    /** Whether readings are recorded (default on). */
    void setOn(boolean on) {
        this.on = on;
    }

    /** Records one reading stamped {@code t}; {@code odometry} is the pose after it was integrated. */
    void record(Kurt2Sensor s, long t, Odometry odometry) {
        if (!on) {
            return;
        }
        switch (s) {
            case Kurt2Sensor.Encoder e -> {
                add(Kurt2Channels.ENCODER_LEFT, t, e.left());
                add(Kurt2Channels.ENCODER_RIGHT, t, e.right());
                add(Kurt2Channels.ODOMETRY_X, t, odometry.x());
                add(Kurt2Channels.ODOMETRY_Y, t, odometry.y());
                add(Kurt2Channels.ODOMETRY_THETA, t, odometry.theta());
            }
            case Kurt2Sensor.Adc a -> {
                for (int i = 0; i < 4; i++) {
                    recordAdc(AdcChannel.of(a.bank() * 4 + i), a.value(i), t);
                }
            }
            case Kurt2Sensor.Bumpers b -> {
                add(Kurt2Channels.BUMPERS, t, b.bumpers());
                add(Kurt2Channels.REMOTE_CONTROL, t, b.remoteControl());
            }
            case Kurt2Sensor.DeadReckoning d -> {
                add(Kurt2Channels.DEADRECK_X, t, d.x());
                add(Kurt2Channels.DEADRECK_Y, t, d.y());
                add(Kurt2Channels.DEADRECK_ORIENTATION, t, d.orientation());
            }
            case Kurt2Sensor.AccumulatedEncoders a -> {
                add(Kurt2Channels.ACCUMULATED_LEFT, t, a.left());
                add(Kurt2Channels.ACCUMULATED_RIGHT, t, a.right());
            }
            case Kurt2Sensor.Tilt tl -> {
                add(Kurt2Channels.TILT_ROLL, t, tl.roll());
                add(Kurt2Channels.TILT_PITCH, t, tl.pitch());
                add(Kurt2Channels.COMPASS, t, tl.compass());
            }
            case Kurt2Sensor.Gyro g -> {
                add(g.board() == 1 ? Kurt2Channels.GYRO_ANGLE : Kurt2Channels.GYRO2_ANGLE, t, g.angleDegrees());
                add(g.board() == 1 ? Kurt2Channels.GYRO_SIGMA : Kurt2Channels.GYRO2_SIGMA, t, g.sigmaDegrees());
            }
            case Kurt2Sensor.RotationUnit r -> add(Kurt2Channels.ROTATION_UNIT, t, r.angle());
            case Kurt2Sensor.Info i -> add(Kurt2Channels.LOOP_COUNT, t, i.loopCount());
        }
    }

    private void recordAdc(AdcChannel c, int raw, long t) {
        add(Kurt2Channels.adc(c.number()), t, raw);
        switch (c.kind()) {
            case INFRARED -> {
                add(Kurt2Channels.infraredRaw(c.label()), t, raw);
                double cm = Kurt2Protocol.infraredCm(raw);
                if (!Double.isNaN(cm)) {
                    add(Kurt2Channels.infrared(c.label()), t, cm);
                }
            }
            case ULTRASOUND -> {
                add(Kurt2Channels.ULTRASOUND_FRONT_RAW, t, raw);
                double cm = Kurt2Protocol.ultrasoundCm(raw);
                if (!Double.isNaN(cm)) {
                    add(Kurt2Channels.ULTRASOUND_FRONT, t, cm);
                }
            }
            case RAW -> add(c.label(), t, raw);
            case UNUSED -> {
            }
        }
    }

    private void add(String id, long t, double value) {
        GenericTrajectory<Double> g = trajectories.computeIfAbsent(id, k -> new GenericTrajectory<>(k, Double.class, 256));
        long stamp = g.isEmpty() ? t : Math.max(t, g.getAbsoluteEnd() + 1);
        g.addDouble(stamp, value);
    }

    /** The trajectories recorded since the last drain, by channel ID; recording starts new ones. */
    Map<String, GenericTrajectory<Double>> drain() {
        Map<String, GenericTrajectory<Double>> out = new LinkedHashMap<>(trajectories);
        trajectories.clear();
        return out;
    }
}
