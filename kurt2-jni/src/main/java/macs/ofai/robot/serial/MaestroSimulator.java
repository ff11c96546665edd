package macs.ofai.robot.serial;

import java.util.function.IntSupplier;

/**
 * A Pololu Maestro (6 channels) at the other end of a serial port, in the compact protocol: Set
 * Target, Set Speed, Set Acceleration (accepted, not modelled), Get Position, Get Moving State,
 * Get Errors. Servos move towards their targets every 10 ms at their speed limit (0.25 µs per
 * 10 ms; 0 = at once); a servo that was off (0) jumps to its first target. A data byte where a
 * command is expected, or a command byte inside a command, sets the serial protocol error bit and
 * the parser resynchronises on the next command byte, as the device does. Baud rate modelled as in
 * {@link SickLms200Simulator}.
 */
public final class MaestroSimulator implements AutoCloseable {
    public static final int CHANNELS = 6;

    private final SerialLink link;
    private final Thread thread;
    private volatile boolean running = true;
    private final int[] target = new int[CHANNELS];
    private final int[] position = new int[CHANNELS];
    private final int[] speed = new int[CHANNELS];
    private int errors;
    private volatile boolean truncateNextReply;

    public MaestroSimulator(SerialLink port, int baud, IntSupplier hostRate) {
        this.link = new GarbledLink(port, new BaudLineModel(hostRate, baud));
        this.thread = new Thread(this::run, "maestro-sim-" + port.name());
        this.thread.setDaemon(true);
        this.thread.start();
    }

    /** The next reply loses its last byte. */
    public void truncateNextReply() {
        truncateNextReply = true;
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

    private void reply(byte[] b) throws SerialDeviceException {
        if (truncateNextReply) {
            truncateNextReply = false;
            b = java.util.Arrays.copyOf(b, b.length - 1);
        }
        link.write(b);
    }

    private void run() {
        byte[] cmd = new byte[4];
        int have = 0;
        int need = 0;
        long nextStep = System.nanoTime();
        byte[] one = new byte[1];
        while (running) {
            try {
                if (System.nanoTime() >= nextStep) {
                    step();
                    nextStep += 10_000_000L;
                }
                int n = link.read(one, 0, 1, 5);
                if (n == 0) {
                    continue;
                }
                int b = one[0] & 0xFF;
                if (b >= 0x80) {
                    if (have > 0) {
                        synchronized (this) {
                            errors |= MaestroServoController.ERROR_SERIAL_PROTOCOL;
                        }
                    }
                    need = switch (b) {
                        case MaestroServoController.SET_TARGET, MaestroServoController.SET_SPEED,
                                MaestroServoController.SET_ACCELERATION -> 4;
                        case MaestroServoController.GET_POSITION -> 2;
                        case MaestroServoController.GET_MOVING_STATE, MaestroServoController.GET_ERRORS -> 1;
                        default -> 0;
                    };
                    if (need == 0) {
                        synchronized (this) {
                            errors |= MaestroServoController.ERROR_SERIAL_PROTOCOL;
                        }
                        have = 0;
                        continue;
                    }
                    cmd[0] = (byte) b;
                    have = 1;
                } else if (have == 0) {
                    synchronized (this) {
                        errors |= MaestroServoController.ERROR_SERIAL_PROTOCOL;
                    }
                    continue;
                } else {
                    cmd[have++] = (byte) b;
                }
                if (have == need) {
                    have = 0;
                    execute(cmd);
                }
            } catch (SerialDeviceException e) {
                return;
            }
        }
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

    @Override
    public void close() {
        running = false;
        try {
            thread.join(1000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        link.close();
    }
}
