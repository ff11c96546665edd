package macs.ofai.robot.serial;

/**
 * Maps a joint angle to a servo pulse width: µs = centre + angle · µs per radian, limited to
 * [min, max].
 */
public record ServoCalibration(double centreMicros, double microsPerRadian, double minMicros, double maxMicros) {
    /** A typical hobby servo: 1500 µs centre, 1000 µs per 90°, 500..2500 µs. */
    public static final ServoCalibration STANDARD = new ServoCalibration(1500, 1000 / (Math.PI / 2), 500, 2500);

    public ServoCalibration {
        if (!(minMicros < maxMicros) || centreMicros < minMicros || centreMicros > maxMicros || microsPerRadian == 0) {
            throw new IllegalArgumentException("servo calibration " + centreMicros + " µs centre, " + microsPerRadian
                    + " µs/rad, " + minMicros + ".." + maxMicros + " µs is not consistent");
        }
    }

    /**
     * The pulse width for {@code radians}.
     *
     * @throws IllegalArgumentException when the angle lies outside the servo's range
     */
    public double micros(double radians) {
        double us = centreMicros + radians * microsPerRadian;
        if (!(us >= minMicros - 1e-9 && us <= maxMicros + 1e-9)) {
            throw new IllegalArgumentException(String.format("angle %.4f rad needs %.1f µs, outside %.0f..%.0f µs",
                    radians, us, minMicros, maxMicros));
        }
        return us;
    }

    /** The angle of a pulse width. */
    public double radians(double micros) {
        return (micros - centreMicros) / microsPerRadian;
    }
}
