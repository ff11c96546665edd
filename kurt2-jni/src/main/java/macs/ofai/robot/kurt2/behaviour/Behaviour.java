package macs.ofai.robot.kurt2.behaviour;

/**
 * A behaviour of the base that the {@link BehaviourRunner} applies: its name is what the behaviour
 * state shows while it is active (and the ApplicationSpace its applications are learned in).
 */
public sealed interface Behaviour {
    /** The behaviour's name, e.g. "drive-forward". */
    String name();

    /**
     * Drives {@code distance} metres straight ahead at up to {@code speed} m/s, holding the heading
     * it started with; stops at once when the front bumper closes.
     */
    record DriveForward(double distance, double speed) implements Behaviour {
        /** The name of the behaviour. */
        public static final String NAME = "drive-forward";

        public DriveForward {
            positive("drive-forward distance", distance);
            positive("drive-forward speed", speed);
        }

        @Override
        public String name() {
            return NAME;
        }
    }

    /**
     * Turns on the spot by {@code angle} radians (positive: counter-clockwise) at up to {@code rate}
     * rad/s; stops at once when a bumper closes.
     */
    record Turn(double angle, double rate) implements Behaviour {
        /** The name of the behaviour. */
        public static final String NAME = "turn";

        public Turn {
            if (!Double.isFinite(angle)) {
                throw new IllegalArgumentException("turn angle must be finite, not " + angle);
            }
            positive("turn rate", rate);
        }

        @Override
        public String name() {
            return NAME;
        }
    }

    /**
     * Drives {@code distance} metres straight back at up to {@code speed} m/s; stops at once when
     * the back bumper closes.
     */
    record BackOff(double distance, double speed) implements Behaviour {
        /** The name of the behaviour. */
        public static final String NAME = "back-off";

        public BackOff {
            positive("back-off distance", distance);
            positive("back-off speed", speed);
        }

        @Override
        public String name() {
            return NAME;
        }
    }

    /**
     * Drives {@code distance} metres straight ahead at up to {@code speed} m/s to get a wedged base
     * free; the same motion as {@link DriveForward}, a behaviour of its own so that its
     * applications (from views the exploration would not drive into) are learned apart.
     */
    record Escape(double distance, double speed) implements Behaviour {
        /** The name of the behaviour. */
        public static final String NAME = "escape";

        public Escape {
            positive("escape distance", distance);
            positive("escape speed", speed);
        }

        @Override
        public String name() {
            return NAME;
        }
    }

    private static void positive(String what, double v) {
        if (!(v > 0) || !Double.isFinite(v)) {
            throw new IllegalArgumentException(what + " must be positive and finite, not " + v);
        }
    }
}
