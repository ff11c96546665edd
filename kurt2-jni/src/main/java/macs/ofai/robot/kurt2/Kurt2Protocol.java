package macs.ofai.robot.kurt2;

/**
 * The Kurt2 base's CAN protocol ({@code recipes/kurt2-can.md}): identifiers, modes, the decoding of
 * every frame into a {@link Kurt2Command} or {@link Kurt2Sensor}, and the sensor conversions
 * (Sharp GP2D12 infrared, ultrasound, tilt). 1 Mbit/s, 11-bit identifiers, big-endian fields.
 */
public final class Kurt2Protocol {
    public static final int ID_CONTROL = 0x001;
    public static final int ID_INFO_1 = 0x004;
    public static final int ID_ADC_0 = 0x005;
    public static final int ID_ADC_1 = 0x006;
    public static final int ID_ADC_2 = 0x007;
    public static final int ID_ADC_3 = 0x008;
    public static final int ID_ENCODER = 0x009;
    public static final int ID_BUMPERC = 0x00A;
    public static final int ID_DEADRECK = 0x00B;
    public static final int ID_GETSPEED = 0x00C;
    public static final int ID_TILT_COMP = 0x00D;
    public static final int ID_GYRO_MC1 = 0x00E;
    public static final int ID_GETROTUNIT = 0x010;
    public static final int ID_GYRO_MC2 = 0x01E;
    public static final int ID_SETROTUNIT = 0x080;

    public static final int MODE_RAW = 0x0000;
    public static final int MODE_SPEED = 0x0001;
    public static final int MODE_SPEED_CM = 0x0002;
    public static final int MODE_RESET = 0xFFFF;
    public static final int MODE_GYRO_CALIBRATE = 0xFF02;
    public static final int MODE_GYRO_RESET = 0xFF03;

    /** Raw gyro counts per degree. */
    public static final double GYRO_RAW_PER_DEGREE = 4992511.0;
    /** Raw tilt counts per g around the zero of 32768. */
    public static final double TILT_RAW_PER_G = 3932.0;

    private Kurt2Protocol() {
    }

    static boolean isFixedMode(int mode) {
        return mode == MODE_RAW || mode == MODE_SPEED || mode == MODE_SPEED_CM || mode == MODE_RESET
                || mode == MODE_GYRO_CALIBRATE || mode == MODE_GYRO_RESET;
    }

    // ------------------------------------------------------------------ decoding

    /**
     * Decodes a host-to-base frame (0x001 CONTROL or 0x080 SETROTUNIT).
     *
     * @return the command, or null when the frame has another identifier
     * @throws Kurt2ProtocolException naming the frame when it has a command identifier but not its layout
     */
    public static Kurt2Command decodeCommand(CanFrame f) {
        if (f.extended() || f.error() || (f.id() != ID_CONTROL && f.id() != ID_SETROTUNIT)) {
            return null;
        }
        if (f.id() == ID_SETROTUNIT) {
            need(f, 2, "SETROTUNIT");
            return new Kurt2Command.SetRotationUnit(s16(f, 0));
        }
        need(f, 2, "CONTROL");
        int mode = u16(f, 0);
        switch (mode) {
            case MODE_RAW -> {
                need(f, 8, "CONTROL RAW");
                int l = f.u8(2);
                int r = f.u8(5);
                if ((l & ~3) != 0 || (r & ~3) != 0) {
                    throw new Kurt2ProtocolException("CONTROL RAW frame " + f + ": direction/brake byte with bits beyond 0-1");
                }
                int lp = u16(f, 3);
                int rp = u16(f, 6);
                if (lp > 1023 || rp > 1023) {
                    throw new Kurt2ProtocolException("CONTROL RAW frame " + f + ": PWM above 1023");
                }
                return new Kurt2Command.Raw(l >> 1, (l & 1) != 0, lp, r >> 1, (r & 1) != 0, rp);
            }
            case MODE_SPEED -> {
                need(f, 6, "CONTROL SPEED");
                return new Kurt2Command.Speed(s16(f, 2), s16(f, 4));
            }
            case MODE_SPEED_CM -> {
                need(f, 8, "CONTROL SPEED_CM");
                int w = u16(f, 6);
                return new Kurt2Command.SpeedCm(s16(f, 2), s16(f, 4), w >> 2, (w >> 1 & 1) != 0, (w & 1) != 0);
            }
            case MODE_RESET -> {
                return new Kurt2Command.Reset();
            }
            case MODE_GYRO_CALIBRATE -> {
                return new Kurt2Command.GyroCalibrate();
            }
            case MODE_GYRO_RESET -> {
                return new Kurt2Command.GyroReset();
            }
            default -> {
                need(f, 6, "CONTROL float form");
                return new Kurt2Command.FloatCommand(mode, s32(f, 2));
            }
        }
    }

    /**
     * Decodes a base-to-host frame.
     *
     * @return the reading, or null when the frame has no Kurt2 sensor identifier
     * @throws Kurt2ProtocolException naming the frame when it is shorter than its layout or a remote frame
     */
    public static Kurt2Sensor decodeSensor(CanFrame f) {
        if (f.extended() || f.error()) {
            return null;
        }
        int id = f.id();
        return switch (id) {
            case ID_INFO_1 -> {
                need(f, 8, "INFO_1");
                yield new Kurt2Sensor.Info(u16(f, 0), u16(f, 2), s32(f, 4) & 0xFFFFFFFFL);
            }
            case ID_ADC_0, ID_ADC_1, ID_ADC_2, ID_ADC_3 -> {
                need(f, 8, "ADC");
                yield new Kurt2Sensor.Adc(id - ID_ADC_0, u16(f, 0), u16(f, 2), u16(f, 4), u16(f, 6));
            }
            case ID_ENCODER -> {
                need(f, 4, "ENCODER");
                yield new Kurt2Sensor.Encoder(s16(f, 0), s16(f, 2));
            }
            case ID_BUMPERC -> {
                need(f, 2, "BUMPERC");
                yield new Kurt2Sensor.Bumpers(f.u8(0), f.u8(1));
            }
            case ID_DEADRECK -> {
                need(f, 8, "DEADRECK");
                yield new Kurt2Sensor.DeadReckoning(s24(f, 0), s24(f, 3), s16(f, 6));
            }
            case ID_GETSPEED -> {
                need(f, 8, "GETSPEED");
                yield new Kurt2Sensor.AccumulatedEncoders(s32(f, 0), s32(f, 4));
            }
            case ID_TILT_COMP -> {
                need(f, 8, "TILT_COMP");
                yield new Kurt2Sensor.Tilt(u16(f, 0), u16(f, 2), s32(f, 4) & 0xFFFFFFFFL);
            }
            case ID_GYRO_MC1, ID_GYRO_MC2 -> {
                need(f, 8, id == ID_GYRO_MC1 ? "GYRO_MC1" : "GYRO_MC2");
                yield new Kurt2Sensor.Gyro(id == ID_GYRO_MC1 ? 1 : 2, s32(f, 0), s32(f, 4));
            }
            case ID_GETROTUNIT -> {
                need(f, 3, "GETROTUNIT");
                yield new Kurt2Sensor.RotationUnit(f.u8(0), s16(f, 1));
            }
            default -> null;
        };
    }

    private static void need(CanFrame f, int bytes, String what) {
        if (f.rtr()) {
            throw new Kurt2ProtocolException(what + " frame " + f + " is a remote frame, not data");
        }
        if (f.length() < bytes) {
            throw new Kurt2ProtocolException(what + " frame " + f + " has " + f.length() + " data bytes, needs "
                    + bytes);
        }
    }

    // ------------------------------------------------------------------ conversions

    /**
     * Sharp GP2D12 infrared (0.10–0.80 m): distance in cm = (30000 / (raw − 10))^(1/1.4) − 10 for raw
     * in 100..800, NaN outside (no valid reading).
     */
    public static double infraredCm(int raw) {
        if (raw < 100 || raw > 800) {
            return Double.NaN;
        }
        return StrictMath.pow(30000.0 / (raw - 10), 1.0 / 1.4) - 10.0;
    }

    /** The raw reading that {@link #infraredCm} maps to {@code cm} (nearest integer; for the simulator). */
    public static int infraredRaw(double cm) {
        return (int) Math.round(30000.0 / StrictMath.pow(cm + 10.0, 1.4) + 10.0);
    }

    /** Ultrasound (0.10–1.00 m): distance in cm = raw · 0.110652 + 11.9231 for raw in 100..1000, NaN outside. */
    public static double ultrasoundCm(int raw) {
        if (raw < 100 || raw > 1000) {
            return Double.NaN;
        }
        return raw * 0.110652 + 11.9231;
    }

    /** The raw reading that {@link #ultrasoundCm} maps to {@code cm} (nearest integer). */
    public static int ultrasoundRaw(double cm) {
        return (int) Math.round((cm - 11.9231) / 0.110652);
    }

    /** Tilt angle in radians: asin((t − 32768) / 3932), g clamped to [−1, 1]. */
    public static double tiltAngle(int t) {
        double g = (t - 32768) / TILT_RAW_PER_G;
        return StrictMath.asin(Math.max(-1.0, Math.min(1.0, g)));
    }

    // ------------------------------------------------------------------ big-endian fields

    static int u16(CanFrame f, int at) {
        return f.u8(at) << 8 | f.u8(at + 1);
    }

    static int s16(CanFrame f, int at) {
        return (short) u16(f, at);
    }

    static int s24(CanFrame f, int at) {
        int v = f.u8(at) << 16 | f.u8(at + 1) << 8 | f.u8(at + 2);
        return v << 8 >> 8;
    }

    static int s32(CanFrame f, int at) {
        return f.u8(at) << 24 | f.u8(at + 1) << 16 | f.u8(at + 2) << 8 | f.u8(at + 3);
    }

    static void putU16(byte[] d, int at, int v) {
        d[at] = (byte) (v >> 8);
        d[at + 1] = (byte) v;
    }

    static void putS24(byte[] d, int at, int v) {
        if (v < -(1 << 23) || v >= 1 << 23) {
            throw new IllegalArgumentException("value " + v + " does not fit a signed 24-bit field");
        }
        d[at] = (byte) (v >> 16);
        d[at + 1] = (byte) (v >> 8);
        d[at + 2] = (byte) v;
    }

    static void putS32(byte[] d, int at, int v) {
        d[at] = (byte) (v >> 24);
        d[at + 1] = (byte) (v >> 16);
        d[at + 2] = (byte) (v >> 8);
        d[at + 3] = (byte) v;
    }

    static void checkS16(String what, int v) {
        if (v < Short.MIN_VALUE || v > Short.MAX_VALUE) {
            throw new IllegalArgumentException(what + " " + v + " does not fit a signed 16-bit field");
        }
    }

    static CanFrame modeOnly(int mode) {
        byte[] d = new byte[8];
        putU16(d, 0, mode);
        return CanFrame.of(ID_CONTROL, d);
    }
}
