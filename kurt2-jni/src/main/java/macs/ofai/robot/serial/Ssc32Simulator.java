package macs.ofai.robot.serial;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.function.IntSupplier;

/**
 * A Lynxmotion SSC-32 at the other end of a serial port: group moves with P, S and T (every servo
 * of a group arrives at the same time: the slowest of T and the S limits, linear in time),
 * {@code Q} ({@code .} done, {@code +} moving), {@code QP} and {@code VER}. Lines it cannot parse
 * are ignored, as the controller does. Servos start at 1500 µs. Baud rate modelled as in
 * {@link SickLms200Simulator}.
 */
public final class Ssc32Simulator implements AutoCloseable {
    public static final String VERSION = "SSC32-V2.50USB";
    private static final int CHANNELS = 32;

    private final SerialLink link;
    private final Thread thread;
    private volatile boolean running = true;
    private final double[] from = new double[CHANNELS];
    private final double[] to = new double[CHANNELS];
    private long moveStart;
    private long moveNanos;
    private volatile boolean garbleNextReply;
    private long ignoredLines;

    public Ssc32Simulator(SerialLink port, int baud, IntSupplier hostRate) {
        this.link = new GarbledLink(port, new BaudLineModel(hostRate, baud));
        java.util.Arrays.fill(from, 1500);
        java.util.Arrays.fill(to, 1500);
        this.thread = new Thread(this::run, "ssc32-sim-" + port.name());
        this.thread.setDaemon(true);
        this.thread.start();
    }

    /** The next reply byte is replaced by '?'. */
    public void garbleNextReply() {
        garbleNextReply = true;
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

    private void run() {
        StringBuilder line = new StringBuilder();
        byte[] one = new byte[1];
        while (running) {
            try {
                if (link.read(one, 0, 1, 20) == 0) {
                    continue;
                }
                char c = (char) (one[0] & 0xFF);
                if (c == '\r') {
                    execute(line.toString().trim());
                    line.setLength(0);
                } else if (line.length() < 1024) {
                    line.append(c);
                }
            } catch (SerialDeviceException e) {
                return;
            }
        }
    }

    private void reply(byte[] b) throws SerialDeviceException {
        if (garbleNextReply && b.length > 0) {
            garbleNextReply = false;
            b = b.clone();
            b[0] = '?';
        }
        link.write(b);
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
