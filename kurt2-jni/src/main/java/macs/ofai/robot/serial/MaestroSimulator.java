package macs.ofai.robot.serial;

import java.util.function.IntSupplier;

/**
 * A Pololu Maestro (6 channels) at the other end of a serial port, in the compact protocol: Set
 * Target, Set Speed, Set Acceleration (accepted, not modelled), Get Position, Get Moving State,
 * Get Errors. Servos move towards their targets every 10 ms at their speed limit (0.25 µs per
 * 10 ms; 0 = at once); a servo that was off (0) jumps to its first target. A data byte where a
 * command is expected, or a command byte inside a command, sets the serial protocol error bit and
 * the parser resynchronises on the next command byte, as the device does. Port, baud model and
 * faults: {@link SerialDeviceSimulator}.
 */
public final class MaestroSimulator extends SerialDeviceSimulator {
    public static final int CHANNELS = 6;

    private final int[] target = new int[CHANNELS];
    private final int[] position = new int[CHANNELS];
    private final int[] speed = new int[CHANNELS];
    private final byte[] cmd = new byte[4];
    private final byte[] one = new byte[1];
    private int have;
    private int need;
    private long nextStep = System.nanoTime();
    private int errors;

    /** A Maestro on {@code port} at {@code baud}; {@code hostRate} as in {@link SerialDeviceSimulator}. */
    public MaestroSimulator(SerialLink port, int baud, IntSupplier hostRate) {
        super(port, hostRate, baud, "maestro-sim");
        start();
    }

    /** The next reply loses its last byte. */
    public void truncateNextReply() {
        faultNextReply(b -> java.util.Arrays.copyOf(b, b.length - 1));
    }

    /** The position of {@code channel} in quarter-µs. */
    public synchronized int position(int channel) {
        return position[channel];
    }

    private synchronized void step() {
        for (int c = 0; c < CHANNELS; c++) {
            int d = target[c] - position[c];
            if (d == 0) {
                continue;
            }
            if (speed[c] == 0 || position[c] == 0) {
                position[c] = target[c];
            } else {
                position[c] += Math.max(-speed[c], Math.min(speed[c], d));
            }
        }
    }

    private synchronized boolean moving() {
        for (int c = 0; c < CHANNELS; c++) {
            if (target[c] != position[c]) {
                return true;
            }
        }
        return false;
    }

    /** One byte of the host (or a 5 ms timeout), and the servos' 10 ms clock. */
    @Override
    protected void serve() throws SerialDeviceException {
        if (System.nanoTime() >= nextStep) {
            step();
            nextStep += 10_000_000L;
        }
        if (link.read(one, 0, 1, 5) == 0) {
            return;
        }
        int b = one[0] & 0xFF;
        if (b >= 0x80) {
            if (have > 0) {
                protocolError();
            }
            need = switch (b) {
                case MaestroServoController.SET_TARGET, MaestroServoController.SET_SPEED,
                        MaestroServoController.SET_ACCELERATION -> 4;
                case MaestroServoController.GET_POSITION -> 2;
                case MaestroServoController.GET_MOVING_STATE, MaestroServoController.GET_ERRORS -> 1;
                default -> 0;
            };
            if (need == 0) {
                protocolError();
                have = 0;
                return;
            }
            cmd[0] = (byte) b;
            have = 1;
        } else if (have == 0) {
            protocolError();
            return;
        } else {
            cmd[have++] = (byte) b;
        }
        if (have == need) {
            have = 0;
            execute(cmd);
        }
    }

    private synchronized void protocolError() {
        errors |= MaestroServoController.ERROR_SERIAL_PROTOCOL;
    }

    private void execute(byte[] c) throws SerialDeviceException {
        int op = c[0] & 0xFF;
        int ch = c[1] & 0xFF;
        int value = (c[2] & 0x7F) | (c[3] & 0x7F) << 7;
        switch (op) {
            case MaestroServoController.SET_TARGET -> {
                synchronized (this) {
                    if (ch < CHANNELS) {
                        target[ch] = value;
                    }
                }
            }
            case MaestroServoController.SET_SPEED -> {
                synchronized (this) {
                    if (ch < CHANNELS) {
                        speed[ch] = value;
                    }
                }
            }
            case MaestroServoController.SET_ACCELERATION -> {
                // accepted; the model has no acceleration ramp
            }
            case MaestroServoController.GET_POSITION -> {
                int p = ch < CHANNELS ? position(ch) : 0;
                reply(new byte[] {(byte) p, (byte) (p >> 8)});
            }
            case MaestroServoController.GET_MOVING_STATE -> reply(new byte[] {(byte) (moving() ? 1 : 0)});
            case MaestroServoController.GET_ERRORS -> {
                int e;
                synchronized (this) {
                    e = errors;
                    errors = 0;
                }
                reply(new byte[] {(byte) e, (byte) (e >> 8)});
            }
            default -> {
            }
        }
    }
}
