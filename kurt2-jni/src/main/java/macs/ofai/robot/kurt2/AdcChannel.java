package macs.ofai.robot.kurt2;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

/**
 * The sixteen channels of the Kurt2 board's four ADC frames (0x005 channels 0–3 … 0x008 channels
 * 12–15, {@code recipes/kurt2-can.md}), by what is wired to them, and the trajectory each one is
 * recorded into besides its raw {@code Kurt2 ADC <n>} channel ({@link Kurt2Channels}).
 */
public enum AdcChannel {
    /** ch0: infrared, back. */
    IR_BACK(0, Kind.INFRARED, "back"),
    /** ch1: infrared, right back. */
    IR_RIGHT_BACK(1, Kind.INFRARED, "right back"),
    /** ch2: infrared, right. */
    IR_RIGHT(2, Kind.INFRARED, "right"),
    /** ch3: not wired. */
    UNUSED_3(3, Kind.UNUSED, null),
    /** ch4: infrared, right front. */
    IR_RIGHT_FRONT(4, Kind.INFRARED, "right front"),
    /** ch5: ultrasound, front. */
    ULTRASOUND_FRONT(5, Kind.ULTRASOUND, "front"),
    /** ch6: infrared, left front. */
    IR_LEFT_FRONT(6, Kind.INFRARED, "left front"),
    /** ch7: infrared, left. */
    IR_LEFT(7, Kind.INFRARED, "left"),
    /** ch8: not wired. */
    UNUSED_8(8, Kind.UNUSED, null),
    /** ch9: infrared, left back. */
    IR_LEFT_BACK(9, Kind.INFRARED, "left back"),
    /** ch10: tilt sensor 1 in older firmware (raw). */
    TILT1(10, Kind.RAW, Kurt2Channels.TILT1_RAW),
    /** ch11: tilt sensor 2 in older firmware (raw). */
    TILT2(11, Kind.RAW, Kurt2Channels.TILT2_RAW),
    /** ch12: motor current left, mA. */
    CURRENT_LEFT(12, Kind.RAW, Kurt2Channels.CURRENT_LEFT),
    /** ch13: motor current right, mA. */
    CURRENT_RIGHT(13, Kind.RAW, Kurt2Channels.CURRENT_RIGHT),
    /** ch14: not wired. */
    UNUSED_14(14, Kind.UNUSED, null),
    /** ch15: board temperature, raw ADC counts. */
    TEMPERATURE(15, Kind.RAW, Kurt2Channels.TEMPERATURE);

    /** What a channel measures, for its conversion. */
    public enum Kind {
        /** A Sharp GP2D12 (raw → cm by {@link Kurt2Protocol#infraredCm}); the label is its position. */
        INFRARED,
        /** The ultrasound sensor (raw → cm by {@link Kurt2Protocol#ultrasoundCm}); the label is its position. */
        ULTRASOUND,
        /** Recorded as read; the label is the trajectory ID. */
        RAW,
        /** Not wired: only the raw ADC trajectory. */
        UNUSED
    }

    private static final AdcChannel[] BY_NUMBER = values();

    private final int number;
    private final Kind kind;
    private final String label;

    AdcChannel(int number, Kind kind, String label) {
        this.number = number;
        this.kind = kind;
        this.label = label;
    }

    /** The channel number, 0..15 (bank = number / 4, index in the frame = number % 4). */
    public int number() {
        return number;
    }

    public Kind kind() {
        return kind;
    }

    /**
     * For INFRARED and ULTRASOUND the sensor's position ("left front"), for RAW the trajectory ID,
     * for UNUSED null.
     */
    public String label() {
        return label;
    }

    /**
     * The channel of that number.
     *
     * @throws IllegalArgumentException outside 0..15
     */
    public static AdcChannel of(int number) {
        if (number < 0 || number >= BY_NUMBER.length) {
            throw new IllegalArgumentException("ADC channel " + number + " is not in 0..15");
        }
        return BY_NUMBER[number];
    }

    /** The infrared channels, in channel order (back, right back, right, right front, left front, left, left back). */
    public static List<AdcChannel> infrared() {
        List<AdcChannel> out = new ArrayList<>();
        for (AdcChannel c : BY_NUMBER) {
            if (c.kind == Kind.INFRARED) {
                out.add(c);
            }
        }
        return Collections.unmodifiableList(out);
    }
}
