package macs.ofai.robot.serial;

/**
 * A Pololu Maestro servo controller in its compact protocol: Set Target 0x84 (channel, target in
 * quarter-microseconds as two 7-bit bytes), Set Speed 0x87, Set Acceleration 0x89, Get Position
 * 0x90 (two bytes back, little-endian), Get Moving State 0x93 (one byte), Get Errors 0xA1 (two
 * bytes). Each query first discards stale input, so a damaged or late reply does not shift the
 * next one; a missing or short reply is a {@link SerialDeviceException} saying so. Not thread-safe.
 */
public final class MaestroServoController implements AutoCloseable {
    public static final int SET_TARGET = 0x84;
    public static final int SET_SPEED = 0x87;
    public static final int SET_ACCELERATION = 0x89;
    public static final int GET_POSITION = 0x90;
    public static final int GET_MOVING_STATE = 0x93;
    public static final int GET_ERRORS = 0xA1;
    /** Error bit: a byte broke the serial protocol. */
    public static final int ERROR_SERIAL_PROTOCOL = 1 << 4;

    private final SerialLink link;
    private int replyTimeoutMillis = 500;

    public MaestroServoController(SerialLink link) {
        this.link = link;
    }

    public void setReplyTimeout(int millis) {
        this.replyTimeoutMillis = millis;
    }

    private static void check(int channel, int value, String what) {
        if (channel < 0 || channel > 23) {
            throw new IllegalArgumentException("Maestro channel " + channel + " is not in 0..23");
        }
        if (value < 0 || value > 0x3FFF) {
            throw new IllegalArgumentException("Maestro " + what + " " + value + " does not fit 14 bits");
        }
    }

    private void command(int cmd, int channel, int value, String what) throws SerialDeviceException {
        check(channel, value, what);
        link.write(new byte[] {(byte) cmd, (byte) channel, (byte) (value & 0x7F), (byte) (value >> 7 & 0x7F)});
    }

    /** The bytes of Set Target for {@code channel} and {@code quarterMicros}. */
    public static byte[] setTargetBytes(int channel, int quarterMicros) {
        check(channel, quarterMicros, "target");
        return new byte[] {(byte) SET_TARGET, (byte) channel, (byte) (quarterMicros & 0x7F), (byte) (quarterMicros >> 7 & 0x7F)};
    }

    /** Sets the target pulse width in quarter-microseconds (0 = off). */
    public void setTarget(int channel, int quarterMicros) throws SerialDeviceException {
        command(SET_TARGET, channel, quarterMicros, "target");
    }

    /** Speed limit in 0.25 µs per 10 ms (0 = unlimited). */
    public void setSpeed(int channel, int speed) throws SerialDeviceException {
        command(SET_SPEED, channel, speed, "speed");
    }

    /** Acceleration limit in 0.25 µs per 10 ms per 80 ms (0 = unlimited). */
    public void setAcceleration(int channel, int acceleration) throws SerialDeviceException {
        command(SET_ACCELERATION, channel, acceleration, "acceleration");
    }

    /** The current pulse width in quarter-microseconds. */
    public int getPosition(int channel) throws SerialDeviceException {
        check(channel, 0, "channel");
        link.discardInput();
        link.write(new byte[] {(byte) GET_POSITION, (byte) channel});
        byte[] r = SerialIo.readExactly(link, 2, replyTimeoutMillis, "Maestro Get Position (0x90) of channel " + channel);
        return (r[0] & 0xFF) | (r[1] & 0xFF) << 8;
    }

    /** Whether any servo is still moving towards its target. */
    public boolean isMoving() throws SerialDeviceException {
        link.discardInput();
        link.write(new byte[] {(byte) GET_MOVING_STATE});
        byte[] r = SerialIo.readExactly(link, 1, replyTimeoutMillis, "Maestro Get Moving State (0x93)");
        if (r[0] != 0 && r[0] != 1) {
            throw new SerialDeviceException(String.format("Maestro Get Moving State (0x93) on %s: reply 0x%02X is not 0 or 1",
                    link.name(), r[0] & 0xFF));
        }
        return r[0] == 1;
    }

    /** The error bits (reading clears them on the device). */
    public int getErrors() throws SerialDeviceException {
        link.discardInput();
        link.write(new byte[] {(byte) GET_ERRORS});
        byte[] r = SerialIo.readExactly(link, 2, replyTimeoutMillis, "Maestro Get Errors (0xA1)");
        return (r[0] & 0xFF) | (r[1] & 0xFF) << 8;
    }

    public SerialLink link() {
        return link;
    }

    @Override
    public void close() {
        link.close();
    }
}
