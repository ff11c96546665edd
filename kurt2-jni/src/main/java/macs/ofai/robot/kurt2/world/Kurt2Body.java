package macs.ofai.robot.kurt2.world;

import java.util.List;

import macs.ofai.robot.kurt2.AdcChannel;

/**
 * The Kurt2's footprint and where its range sensors sit, in the base's frame (x forward, y left,
 * metres, angles in radians counter-clockwise; origin at the centre of the axles).
 *
 * <p>The public material on the base ({@code recipes/kurt2-can.md}) names the sensors by position
 * (ADC channels: back, right back, right, right front, ultrasound front, left front, left, left
 * back) and gives their ranges, not their mounting; the mounting here is ours: a 0.44 × 0.34 m
 * hull, each sensor on the hull at its named position, the corner infrared sensors looking 10°
 * (front) and 135° (back) out from the heading, the side ones straight out, the ultrasound
 * straight ahead with a ±20° cone.
 */
public final class Kurt2Body {
    /** From the centre to the front (and back) of the hull, m. */
    public static final double HALF_LENGTH = 0.22;
    /** From the centre to either side of the hull, m. */
    public static final double HALF_WIDTH = 0.17;
    /** The corner sensors sit at the corners of the hull, this far from the centre line, m. */
    public static final double CORNER_OFFSET = HALF_WIDTH;
    /** Half the opening of the ultrasound cone, radians (±20°). */
    public static final double ULTRASOUND_HALF_CONE = Math.toRadians(20);
    /** Rays cast across the ultrasound cone (the nearest echo counts). */
    public static final int ULTRASOUND_RAYS = 21;

    /** A range sensor: its ADC channel, position on the hull and direction, in the base's frame. */
    public record Mount(AdcChannel channel, double x, double y, double direction) {
    }

    /** The seven infrared sensors and the ultrasound, in ADC channel order. */
    public static final List<Mount> SENSORS = List.of(
            new Mount(AdcChannel.IR_BACK, -HALF_LENGTH, 0, Math.PI),
            new Mount(AdcChannel.IR_RIGHT_BACK, -HALF_LENGTH, -CORNER_OFFSET, Math.toRadians(-135)),
            new Mount(AdcChannel.IR_RIGHT, 0, -HALF_WIDTH, -Math.PI / 2),
            new Mount(AdcChannel.IR_RIGHT_FRONT, HALF_LENGTH, -CORNER_OFFSET, Math.toRadians(-10)),
            new Mount(AdcChannel.ULTRASOUND_FRONT, HALF_LENGTH, 0, 0),
            new Mount(AdcChannel.IR_LEFT_FRONT, HALF_LENGTH, CORNER_OFFSET, Math.toRadians(10)),
            new Mount(AdcChannel.IR_LEFT, 0, HALF_WIDTH, Math.PI / 2),
            new Mount(AdcChannel.IR_LEFT_BACK, -HALF_LENGTH, CORNER_OFFSET, Math.toRadians(135)));

    private Kurt2Body() {
    }

    /** The hull at pose (x, y, heading). */
    public static Polygon hull(double x, double y, double heading) {
        return Polygon.rectangle(x, y, 2 * HALF_WIDTH, 2 * HALF_LENGTH, heading);
    }
}
