package macs.ofai.robot.kurt2;

/**
 * A host-to-base frame of the Kurt2 protocol (CAN ID 0x001 CONTROL, 0x080 SETROTUNIT), as
 * {@code recipes/kurt2-can.md} lays it out: multi-byte fields big-endian, DLC 8. {@link #encode()}
 * gives the frame; {@link Kurt2Protocol#decodeCommand(CanFrame)} reads one back (the simulator's
 * side).
 */
public sealed interface Kurt2Command {
    /** The CAN frame of this command. */
    CanFrame encode();

    /** PWM value that stops a motor: the PWM is inverted, 1023 = stop, 0 = full power. */
    int PWM_STOP = 1023;

    /**
     * RAW mode (0x0000): direction (0 forward, 1 backward), brake and inverted PWM per side.
     */
    record Raw(int leftDirection, boolean leftBrake, int leftPwm, int rightDirection, boolean rightBrake,
            int rightPwm) implements Kurt2Command {
        public Raw {
            checkDirection("left", leftDirection);
            checkDirection("right", rightDirection);
            checkPwm("left", leftPwm);
            checkPwm("right", rightPwm);
        }

        /** The hard stop: PWM 1023, direction 0, brake on both sides. */
        public static Raw hardStop() {
            return new Raw(0, true, PWM_STOP, 0, true, PWM_STOP);
        }

        @Override
        public CanFrame encode() {
            byte[] d = new byte[8];
            Kurt2Protocol.putU16(d, 0, Kurt2Protocol.MODE_RAW);
            d[2] = (byte) (leftDirection << 1 | (leftBrake ? 1 : 0));
            Kurt2Protocol.putU16(d, 3, leftPwm);
            d[5] = (byte) (rightDirection << 1 | (rightBrake ? 1 : 0));
            Kurt2Protocol.putU16(d, 6, rightPwm);
            return CanFrame.of(Kurt2Protocol.ID_CONTROL, d);
        }

        private static void checkDirection(String side, int d) {
            if (d != 0 && d != 1) {
                throw new IllegalArgumentException(side + " direction " + d + " is not 0 (forward) or 1 (backward)");
            }
        }

        private static void checkPwm(String side, int pwm) {
            if (pwm < 0 || pwm > 1023) {
                throw new IllegalArgumentException(side + " PWM " + pwm + " is not in 0..1023");
            }
        }
    }

    /** SPEED mode (0x0001): left and right speed, signed 16, firmware units (undocumented). */
    record Speed(int left, int right) implements Kurt2Command {
        public Speed {
            Kurt2Protocol.checkS16("left speed", left);
            Kurt2Protocol.checkS16("right speed", right);
        }

        @Override
        public CanFrame encode() {
            byte[] d = new byte[8];
            Kurt2Protocol.putU16(d, 0, Kurt2Protocol.MODE_SPEED);
            Kurt2Protocol.putU16(d, 2, left);
            Kurt2Protocol.putU16(d, 4, right);
            return CanFrame.of(Kurt2Protocol.ID_CONTROL, d);
        }
    }

    /**
     * SPEED_CM mode (0x0002): left and right wheel speed in cm/s (signed 16) and the word
     * {@code ((|int(100 ω / π)| << 1 | sign) << 1) | antiWindup} in bytes 6–7.
     *
     * @param omegaField |int(100 ω/π)|, 0..16383
     * @param negative   the sign bit of ω
     */
    record SpeedCm(int leftCmPerS, int rightCmPerS, int omegaField, boolean negative, boolean antiWindup)
            implements Kurt2Command {
        public SpeedCm {
            Kurt2Protocol.checkS16("left speed (cm/s)", leftCmPerS);
            Kurt2Protocol.checkS16("right speed (cm/s)", rightCmPerS);
            if (omegaField < 0 || omegaField > 0x3FFF) {
                throw new IllegalArgumentException("SPEED_CM omega field " + omegaField + " is not in 0..16383");
            }
        }

        /** The frame the public driver always sends: ω = 0 with the anti-windup bit set. */
        public static SpeedCm of(int leftCmPerS, int rightCmPerS) {
            return new SpeedCm(leftCmPerS, rightCmPerS, 0, false, true);
        }

        /** With ω in rad/s encoded as |int(100 ω / π)| and its sign. */
        public static SpeedCm withOmega(int leftCmPerS, int rightCmPerS, double omega, boolean antiWindup) {
            int field = (int) Math.abs((long) (100.0 * omega / Math.PI));
            return new SpeedCm(leftCmPerS, rightCmPerS, field, omega < 0, antiWindup);
        }

        /** ω in rad/s as the field encodes it (truncated to 1/100 of π). */
        public double omega() {
            return (negative ? -1 : 1) * omegaField * Math.PI / 100.0;
        }

        @Override
        public CanFrame encode() {
            byte[] d = new byte[8];
            Kurt2Protocol.putU16(d, 0, Kurt2Protocol.MODE_SPEED_CM);
            Kurt2Protocol.putU16(d, 2, leftCmPerS);
            Kurt2Protocol.putU16(d, 4, rightCmPerS);
            Kurt2Protocol.putU16(d, 6, ((omegaField << 1 | (negative ? 1 : 0)) << 1) | (antiWindup ? 1 : 0));
            return CanFrame.of(Kurt2Protocol.ID_CONTROL, d);
        }
    }

    /** Microcontroller reset: mode 0xFFFF, the rest zero. */
    record Reset() implements Kurt2Command {
        @Override
        public CanFrame encode() {
            return Kurt2Protocol.modeOnly(Kurt2Protocol.MODE_RESET);
        }
    }

    /** Gyro calibration: bytes 0xFF 0x02, the rest zero. */
    record GyroCalibrate() implements Kurt2Command {
        @Override
        public CanFrame encode() {
            return Kurt2Protocol.modeOnly(Kurt2Protocol.MODE_GYRO_CALIBRATE);
        }
    }

    /** Gyro reset: bytes 0xFF 0x03, the rest zero. */
    record GyroReset() implements Kurt2Command {
        @Override
        public CanFrame encode() {
            return Kurt2Protocol.modeOnly(Kurt2Protocol.MODE_GYRO_RESET);
        }
    }

    /**
     * The float form of a CONTROL frame: mode in bytes 0–1, value × 10⁶ as signed 32 in bytes 2–5.
     *
     * @param scaled the value × 10⁶, as sent
     */
    record FloatCommand(int mode, int scaled) implements Kurt2Command {
        public FloatCommand {
            if (mode < 0 || mode > 0xFFFF) {
                throw new IllegalArgumentException("float command mode 0x" + Integer.toHexString(mode)
                        + " is not 16 bits");
            }
            if (Kurt2Protocol.isFixedMode(mode)) {
                throw new IllegalArgumentException("mode 0x" + Integer.toHexString(mode)
                        + " is a fixed CONTROL mode, not a float command");
            }
        }

        /** mode with {@code value} (rounded to 10⁻⁶). */
        public static FloatCommand of(int mode, double value) {
            double s = Math.rint(value * 1e6);
            if (s < Integer.MIN_VALUE || s > Integer.MAX_VALUE) {
                throw new IllegalArgumentException("float command value " + value + " exceeds ±2147.483647");
            }
            return new FloatCommand(mode, (int) s);
        }

        /** The value (scaled / 10⁶). */
        public double value() {
            return scaled / 1e6;
        }

        @Override
        public CanFrame encode() {
            byte[] d = new byte[8];
            Kurt2Protocol.putU16(d, 0, mode);
            Kurt2Protocol.putS32(d, 2, scaled);
            return CanFrame.of(Kurt2Protocol.ID_CONTROL, d);
        }
    }

    /** SETROTUNIT (0x080): bytes 0–1 ticks = ω / 2π × 10240 / 20, signed 16. */
    record SetRotationUnit(int ticks) implements Kurt2Command {
        public SetRotationUnit {
            Kurt2Protocol.checkS16("rotation unit ticks", ticks);
        }

        /** From ω in rad/s (truncated toward zero, as a C cast does). */
        public static SetRotationUnit ofRadPerSecond(double omega) {
            return new SetRotationUnit((int) (omega / (2 * Math.PI) * 10240.0 / 20.0));
        }

        @Override
        public CanFrame encode() {
            byte[] d = new byte[8];
            Kurt2Protocol.putU16(d, 0, ticks);
            return CanFrame.of(Kurt2Protocol.ID_SETROTUNIT, d);
        }
    }
}
