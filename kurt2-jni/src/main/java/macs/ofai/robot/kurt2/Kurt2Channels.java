package macs.ofai.robot.kurt2;

import java.util.List;

/**
 * The IDs of the GenericTrajectories the Kurt2 driver records (all of type Double, stamped in
 * milliseconds of the wall clock at reception). Raw channels keep the firmware's numbers; derived
 * ones carry SI units or centimetres as named. An invalid infrared or ultrasound reading (raw
 * outside its range) is left out of the distance channel but kept in the raw one.
 */
public final class Kurt2Channels {
    private Kurt2Channels() {
    }

    public static final String ENCODER_LEFT = "Kurt2 encoder left";           // ticks per 10 ms frame
    public static final String ENCODER_RIGHT = "Kurt2 encoder right";
    public static final String ODOMETRY_X = "Kurt2 odometry x";               // m
    public static final String ODOMETRY_Y = "Kurt2 odometry y";               // m
    public static final String ODOMETRY_THETA = "Kurt2 odometry theta";       // rad, counter-clockwise
    public static final String ACCUMULATED_LEFT = "Kurt2 accumulated encoder left";   // ticks
    public static final String ACCUMULATED_RIGHT = "Kurt2 accumulated encoder right";
    public static final String DEADRECK_X = "Kurt2 dead reckoning x";         // firmware units
    public static final String DEADRECK_Y = "Kurt2 dead reckoning y";
    public static final String DEADRECK_ORIENTATION = "Kurt2 dead reckoning orientation";
    public static final String BUMPERS = "Kurt2 bumpers";                     // bit field
    public static final String REMOTE_CONTROL = "Kurt2 remote control";
    public static final String TILT_ROLL = "Kurt2 tilt roll";                 // rad
    public static final String TILT_PITCH = "Kurt2 tilt pitch";               // rad
    public static final String COMPASS = "Kurt2 compass";                     // raw
    public static final String GYRO_ANGLE = "Kurt2 gyro angle";               // degrees, board 1
    public static final String GYRO_SIGMA = "Kurt2 gyro sigma";               // degrees, board 1
    public static final String GYRO2_ANGLE = "Kurt2 gyro 2 angle";            // degrees, board 2
    public static final String GYRO2_SIGMA = "Kurt2 gyro 2 sigma";
    public static final String ROTATION_UNIT = "Kurt2 rotation unit angle";   // rad
    public static final String CURRENT_LEFT = "Kurt2 motor current left";     // mA
    public static final String CURRENT_RIGHT = "Kurt2 motor current right";   // mA
    public static final String TEMPERATURE = "Kurt2 board temperature";       // raw ADC counts
    public static final String TILT1_RAW = "Kurt2 tilt1 raw";                 // ADC ch10, older firmware
    public static final String TILT2_RAW = "Kurt2 tilt2 raw";                 // ADC ch11
    public static final String LOOP_COUNT = "Kurt2 loop count";

    /** The infrared sensors in ADC channel order, by position ({@link AdcChannel#infrared()}). */
    public static final List<String> INFRARED_POSITIONS = AdcChannel.infrared().stream().map(AdcChannel::label).toList();

    /** "IR sensor &lt;position&gt;" in cm, e.g. "IR sensor left front". */
    public static String infrared(String position) {
        return "IR sensor " + position;
    }

    /** "IR sensor &lt;position&gt; raw": the ADC value. */
    public static String infraredRaw(String position) {
        return "IR sensor " + position + " raw";
    }

    public static final String ULTRASOUND_FRONT = "Ultrasound front";         // cm
    public static final String ULTRASOUND_FRONT_RAW = "Ultrasound front raw";

    /** "Kurt2 ADC &lt;n&gt;": every ADC channel's raw value, 0..15. */
    public static String adc(int channel) {
        return "Kurt2 ADC " + channel;
    }
}
