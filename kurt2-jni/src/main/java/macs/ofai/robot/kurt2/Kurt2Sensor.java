package macs.ofai.robot.kurt2;

/**
 * A base-to-host frame of the Kurt2 protocol (CAN IDs 0x004–0x01E), decoded; field layouts as in
 * {@code recipes/kurt2-can.md}. {@link #encode()} writes the frame back (the simulator's side);
 * {@link Kurt2Protocol#decodeSensor(CanFrame)} reads it.
 */
public sealed interface Kurt2Sensor {
    /** The CAN frame of this reading (DLC 8, unused bytes zero). */
    CanFrame encode();

    /** INFO_1 (0x004): hardware id, firmware version, loop count (unsigned 32). */
    record Info(int hardwareId, int firmwareVersion, long loopCount) implements Kurt2Sensor {
        @Override
        public CanFrame encode() {
            byte[] d = new byte[8];
            Kurt2Protocol.putU16(d, 0, hardwareId);
            Kurt2Protocol.putU16(d, 2, firmwareVersion);
            Kurt2Protocol.putS32(d, 4, (int) loopCount);
            return CanFrame.of(Kurt2Protocol.ID_INFO_1, d);
        }
    }

    /**
     * One of the four ADC frames: bank 0 (0x005) = channels 0–3 … bank 3 (0x008) = channels 12–15,
     * four unsigned 16-bit values. Channel meanings: 0 ir_back, 1 ir_right_back, 2 ir_right,
     * 3 unused; 4 ir_right_front, 5 ultrasound front, 6 ir_left_front, 7 ir_left; 8 (unused),
     * 9 ir_left_back, 10–11 tilt1/tilt2 in older firmware; 12 motor current left (mA), 13 motor
     * current right (mA), 14 (unused), 15 board temperature (raw ADC counts).
     */
    record Adc(int bank, int c0, int c1, int c2, int c3) implements Kurt2Sensor {
        public Adc {
            if (bank < 0 || bank > 3) {
                throw new IllegalArgumentException("ADC bank " + bank + " is not in 0..3");
            }
        }

        /** The value of channel {@code bank * 4 + i}. */
        public int value(int i) {
            return switch (i) {
                case 0 -> c0;
                case 1 -> c1;
                case 2 -> c2;
                case 3 -> c3;
                default -> throw new IndexOutOfBoundsException("ADC frame index " + i + " is not in 0..3");
            };
        }

        @Override
        public CanFrame encode() {
            byte[] d = new byte[8];
            Kurt2Protocol.putU16(d, 0, c0);
            Kurt2Protocol.putU16(d, 2, c1);
            Kurt2Protocol.putU16(d, 4, c2);
            Kurt2Protocol.putU16(d, 6, c3);
            return CanFrame.of(Kurt2Protocol.ID_ADC_0 + bank, d);
        }
    }

    /** ENCODER (0x009): signed 16-bit tick deltas of the left and right wheels, every 10 ms. */
    record Encoder(int left, int right) implements Kurt2Sensor {
        @Override
        public CanFrame encode() {
            byte[] d = new byte[8];
            Kurt2Protocol.putU16(d, 0, left);
            Kurt2Protocol.putU16(d, 2, right);
            return CanFrame.of(Kurt2Protocol.ID_ENCODER, d);
        }
    }

    /** BUMPERC (0x00A): byte 0 bumper bits, byte 1 remote control. */
    record Bumpers(int bumpers, int remoteControl) implements Kurt2Sensor {
        /** Whether bumper bit {@code i} (0..7) is set. */
        public boolean pressed(int i) {
            return (bumpers >> i & 1) != 0;
        }

        @Override
        public CanFrame encode() {
            byte[] d = new byte[8];
            d[0] = (byte) bumpers;
            d[1] = (byte) remoteControl;
            return CanFrame.of(Kurt2Protocol.ID_BUMPERC, d);
        }
    }

    /** DEADRECK (0x00B): the firmware's dead reckoning, x and y signed 24, orientation signed 16 (firmware units). */
    record DeadReckoning(int x, int y, int orientation) implements Kurt2Sensor {
        @Override
        public CanFrame encode() {
            byte[] d = new byte[8];
            Kurt2Protocol.putS24(d, 0, x);
            Kurt2Protocol.putS24(d, 3, y);
            Kurt2Protocol.putU16(d, 6, orientation);
            return CanFrame.of(Kurt2Protocol.ID_DEADRECK, d);
        }
    }

    /** GETSPEED (0x00C) in the MACS definition: accumulated encoder counts, left and right, signed 32. */
    record AccumulatedEncoders(int left, int right) implements Kurt2Sensor {
        @Override
        public CanFrame encode() {
            byte[] d = new byte[8];
            Kurt2Protocol.putS32(d, 0, left);
            Kurt2Protocol.putS32(d, 4, right);
            return CanFrame.of(Kurt2Protocol.ID_GETSPEED, d);
        }
    }

    /**
     * TILT_COMP (0x00D): raw tilt t0 (roll), t1 (pitch) unsigned 16, compass (bytes 4–7, unsigned 32).
     * g = (t − 32768) / 3932, angle = asin(g).
     */
    record Tilt(int t0, int t1, long compass) implements Kurt2Sensor {
        /** Roll in radians. */
        public double roll() {
            return Kurt2Protocol.tiltAngle(t0);
        }

        /** Pitch in radians. */
        public double pitch() {
            return Kurt2Protocol.tiltAngle(t1);
        }

        @Override
        public CanFrame encode() {
            byte[] d = new byte[8];
            Kurt2Protocol.putU16(d, 0, t0);
            Kurt2Protocol.putU16(d, 2, t1);
            Kurt2Protocol.putS32(d, 4, (int) compass);
            return CanFrame.of(Kurt2Protocol.ID_TILT_COMP, d);
        }
    }

    /**
     * GYRO_MC1 (0x00E, board 1) / GYRO_MC2 (0x01E, board 2): raw angle signed 32
     * (degrees = raw / 4992511.0) and σ signed 32 (degrees = value / 10000).
     */
    record Gyro(int board, int raw, int sigmaRaw) implements Kurt2Sensor {
        public Gyro {
            if (board != 1 && board != 2) {
                throw new IllegalArgumentException("gyro board " + board + " is not 1 or 2");
            }
        }

        /** The angle in degrees. */
        public double angleDegrees() {
            return raw / Kurt2Protocol.GYRO_RAW_PER_DEGREE;
        }

        /** The standard deviation of the angle in degrees. */
        public double sigmaDegrees() {
            return sigmaRaw / 10000.0;
        }

        @Override
        public CanFrame encode() {
            byte[] d = new byte[8];
            Kurt2Protocol.putS32(d, 0, raw);
            Kurt2Protocol.putS32(d, 4, sigmaRaw);
            return CanFrame.of(board == 1 ? Kurt2Protocol.ID_GYRO_MC1 : Kurt2Protocol.ID_GYRO_MC2, d);
        }
    }

    /** GETROTUNIT (0x010): byte 0 as sent (not documented), bytes 1–2 raw signed 16; angle = raw · 2π / 10240. */
    record RotationUnit(int status, int raw) implements Kurt2Sensor {
        /** The angle in radians. */
        public double angle() {
            return raw * 2 * Math.PI / 10240.0;
        }

        @Override
        public CanFrame encode() {
            byte[] d = new byte[8];
            d[0] = (byte) status;
            Kurt2Protocol.putU16(d, 1, raw);
            return CanFrame.of(Kurt2Protocol.ID_GETROTUNIT, d);
        }
    }
}
