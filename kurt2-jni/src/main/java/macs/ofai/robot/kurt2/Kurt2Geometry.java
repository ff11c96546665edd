package macs.ofai.robot.kurt2;

/**
 * The Kurt2 base's wheel geometry: wheel perimeter (m), axis length (m), turning adaptation (the
 * skid-steer correction of the heading change) and encoder ticks per wheel turn.
 */
public record Kurt2Geometry(double wheelPerimeter, double axisLength, double turningAdaptation, int ticksPerTurn) {
    /** KURT2 indoor defaults: 0.379 m, 0.28 m, 0.69, 21950 ticks. */
    public static final Kurt2Geometry INDOOR = new Kurt2Geometry(0.379, 0.28, 0.69, 21950);
    /** KURT2 outdoor variant: 0.518 m, 0.39 m, 0.64, 21950 ticks. */
    public static final Kurt2Geometry OUTDOOR = new Kurt2Geometry(0.518, 0.39, 0.64, 21950);

    public Kurt2Geometry {
        if (!(wheelPerimeter > 0) || !(axisLength > 0) || !(turningAdaptation > 0) || ticksPerTurn <= 0) {
            throw new IllegalArgumentException("geometry needs positive perimeter, axis, turning adaptation and ticks: "
                    + wheelPerimeter + ", " + axisLength + ", " + turningAdaptation + ", " + ticksPerTurn);
        }
    }

    /** Metres a wheel travels for {@code ticks} encoder ticks. */
    public double distance(double ticks) {
        return wheelPerimeter * ticks / ticksPerTurn;
    }

    /** Encoder ticks for {@code metres} of wheel travel. */
    public double ticks(double metres) {
        return metres * ticksPerTurn / wheelPerimeter;
    }

    /**
     * Wheel speeds (m/s) for a body speed {@code v} (m/s) and turn rate {@code omega} (rad/s), as the
     * public driver computes them: v_left = v − axis·ω, v_right = v + axis·ω.
     */
    public double[] wheelSpeeds(double v, double omega) {
        return new double[] {v - axisLength * omega, v + axisLength * omega};
    }

    /** The heading change for wheel travels {@code left}, {@code right} (m): (right − left) / axis · adaptation, counter-clockwise. */
    public double headingChange(double left, double right) {
        return (right - left) / axisLength * turningAdaptation;
    }

    /** The geometry named "indoor" or "outdoor". */
    public static Kurt2Geometry named(String name) {
        return switch (name) {
            case "indoor" -> INDOOR;
            case "outdoor" -> OUTDOOR;
            default -> throw new IllegalArgumentException("geometry '" + name + "' is not indoor or outdoor");
        };
    }
}
