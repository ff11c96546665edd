package macs.ofai.robot.serial;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.function.IntSupplier;

/**
 * A Lynxmotion SSC-32 at the other end of a serial port: group moves with P, S and T (every servo
 * of a group arrives at the same time: the slowest of T and the S limits, linear in time),
 * {@code Q} ({@code .} done, {@code +} moving), {@code QP} and {@code VER}. Lines it cannot parse
 * are ignored, as the controller does. Servos start at 1500 µs. Port, baud model and faults:
 * {@link SerialDeviceSimulator}.
 */
public final class Ssc32Simulator extends SerialDeviceSimulator {
    public static final String VERSION = "SSC32-V2.50USB";
    private static final int CHANNELS = 32;

    private final double[] from = new double[CHANNELS];
    private final double[] to = new double[CHANNELS];
    private long moveStart;
    private long moveNanos;
    private long ignoredLines;
    private final StringBuilder line = new StringBuilder();
    private final byte[] one = new byte[1];

    /** An SSC-32 on {@code port} at {@code baud}; {@code hostRate} as in {@link SerialDeviceSimulator}. */
    public Ssc32Simulator(SerialLink port, int baud, IntSupplier hostRate) {
        super(port, hostRate, baud, "ssc32-sim");
        java.util.Arrays.fill(from, 1500);
        java.util.Arrays.fill(to, 1500);
        start();
    }

    /** The first byte of the next reply is replaced by '?'. */
    public void garbleNextReply() {
        faultNextReply(b -> {
            if (b.length > 0) {
                b[0] = '?';
            }
            return b;
        });
    }

    /** The pulse width of {@code channel} now, µs. */
    public synchronized double pulse(int channel) {
        double f = moveNanos == 0 ? 1 : Math.min(1, (System.nanoTime() - moveStart) / (double) moveNanos);
        return from[channel] + (to[channel] - from[channel]) * f;
    }

    public synchronized long ignoredLines() {
        return ignoredLines;
    }

    private synchronized boolean moving() {
        return moveNanos > 0 && System.nanoTime() - moveStart < moveNanos;
    }

    /** One byte of the host (or a 20 ms timeout); a carriage return ends the line, which is executed. */
    @Override
    protected void serve() throws SerialDeviceException {
        if (link.read(one, 0, 1, 20) == 0) {
            return;
        }
        char c = (char) (one[0] & 0xFF);
        if (c == '\r') {
            execute(line.toString().trim());
            line.setLength(0);
        } else if (line.length() < 1024) {
            line.append(c);
        }
    }

    private void execute(String cmd) throws SerialDeviceException {
        if (cmd.isEmpty()) {
            return;
        }
        if (cmd.equals("Q")) {
            reply(new byte[] {(byte) (moving() ? '+' : '.')});
            return;
        }
        if (cmd.equals("VER")) {
            reply((VERSION + "\r").getBytes(StandardCharsets.US_ASCII));
            return;
        }
        if (cmd.startsWith("QP")) {
            String[] parts = cmd.split("\\s+");
            List<Integer> chans = new ArrayList<>();
            for (int i = 0; i + 1 < parts.length; i += 2) {
                if (!parts[i].equals("QP")) {
                    ignore();
                    return;
                }
                try {
                    chans.add(Integer.parseInt(parts[i + 1]));
                } catch (NumberFormatException e) {
                    ignore();
                    return;
                }
            }
            byte[] r = new byte[chans.size()];
            for (int i = 0; i < r.length; i++) {
                int ch = chans.get(i);
                r[i] = (byte) (ch < CHANNELS ? Math.round(pulse(ch) / 10) : 0);
            }
            reply(r);
            return;
        }
        if (cmd.startsWith("#")) {
            group(cmd);
            return;
        }
        ignore();
    }

    private synchronized void ignore() {
        ignoredLines++;
    }

    private void group(String cmd) {
        List<int[]> moves = new ArrayList<>(); // channel, pulse, speed
        int time = 0;
        try {
            String[] tok = cmd.replace("#", " #").trim().split("\\s+");
            int[] cur = null;
            for (String t : tok) {
                char k = t.charAt(0);
                int v = Integer.parseInt(t.substring(1));
                switch (k) {
                    case '#' -> {
                        cur = new int[] {v, -1, 0};
                        moves.add(cur);
                    }
                    case 'P' -> cur[1] = v;
                    case 'S' -> cur[2] = v;
                    case 'T' -> time = v;
                    default -> throw new IllegalArgumentException(t);
                }
            }
            for (int[] m : moves) {
                if (m[0] < 0 || m[0] >= CHANNELS || m[1] < 500 || m[1] > 2500) {
                    throw new IllegalArgumentException(cmd);
                }
            }
        } catch (RuntimeException e) {
            ignore();
            return;
        }
        synchronized (this) {
            double seconds = time / 1000.0;
            for (int[] m : moves) {
                double now = pulse(m[0]);
                if (m[2] > 0) {
                    seconds = Math.max(seconds, Math.abs(m[1] - now) / m[2]);
                }
            }
            for (int c = 0; c < CHANNELS; c++) {
                from[c] = pulse(c);
            }
            System.arraycopy(from, 0, to, 0, CHANNELS);
            for (int[] m : moves) {
                to[m[0]] = m[1];
            }
            moveStart = System.nanoTime();
            moveNanos = (long) (seconds * 1e9);
        }
    }
}
