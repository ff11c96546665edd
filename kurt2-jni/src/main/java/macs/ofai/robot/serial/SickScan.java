package macs.ofai.robot.serial;

/**
 * One LMS 200 scan: the measured values of a 0xB0 telegram. Each value's range is
 * lo + 256·(hi &amp; 0x1F) in the scan's units; the top three bits of hi are flags. Angles run
 * counter-clockwise from the scanner's right: value i lies at (180 − angularRange) / 2 + i ·
 * resolution / 100 degrees.
 *
 * @param timeMillis   when the telegram was decoded (wall clock)
 * @param angularRange 180 or 100 degrees
 * @param resolution   angular resolution in 1/100 degree (100, 50, 25)
 * @param units        bits 14–15 of the count word: 0 = cm, 1 = mm, 2 = 10 cm
 * @param raw          the range values, 13 bits each, in {@code units}
 * @param flags        the top three bits of each value
 * @param status       the scanner's status byte
 */
public record SickScan(long timeMillis, int angularRange, int resolution, int units, int[] raw, int[] flags, int status) {
    public SickScan {
        raw = raw.clone();
        flags = flags.clone();
    }

    /** The number of values. */
    public int size() {
        return raw.length;
    }

    /** The range of value {@code i} in metres. */
    public double range(int i) {
        double scale = switch (units) {
            case 0 -> 0.01;
            case 1 -> 0.001;
            case 2 -> 0.1;
            default -> throw new IllegalStateException("LMS 200 units code " + units + " is reserved");
        };
        return raw[i] * scale;
    }

    /** The angle of value {@code i} in degrees. */
    public double angleDegrees(int i) {
        return (180 - angularRange) / 2.0 + i * resolution / 100.0;
    }

    /** The raw values (a copy). */
    @Override
    public int[] raw() {
        return raw.clone();
    }

    @Override
    public int[] flags() {
        return flags.clone();
    }

    /** How many values a variant yields: angularRange · 100 / resolution + 1. */
    public static int valueCount(int angularRange, int resolution) {
        return angularRange * 100 / resolution + 1;
    }
}
