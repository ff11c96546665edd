package macs.ofai.robot.serial;

import java.nio.charset.StandardCharsets;
import java.util.Arrays;

/**
 * A small arm on a Lynxmotion SSC-32 servo controller, in its ASCII protocol: a group move
 * {@code #<ch> P<µs> [S<µs/s>] ... [T<ms>]\r} moves every named servo so that all arrive together;
 * {@code Q\r} answers {@code .} when the move is done and {@code +} while it runs;
 * {@code QP <ch>\r} answers one byte per channel, the pulse width / 10 µs; {@code VER\r} the
 * firmware version. Each query starts with a CR, which ends any line a glitch left half-written
 * (the controller ignores an empty line), so the query is parsed on its own. Joints are numbered 0..n−1 and mapped to channels and calibrations. A reply
 * that is missing, short or not of the protocol is a {@link SerialDeviceException} saying so; stale
 * input is discarded before each query. Not thread-safe.
 */
public final class Ssc32Arm implements AutoCloseable {
    private final SerialLink link;
    private final int[] channels;
    private final ServoCalibration[] calibrations;
    private int replyTimeoutMillis = 500;

    /** An arm whose joint i is the servo on {@code channels[i]} with {@code calibrations[i]}. */
    public Ssc32Arm(SerialLink link, int[] channels, ServoCalibration[] calibrations) {
        if (channels.length != calibrations.length) {
            throw new IllegalArgumentException(channels.length + " channels but " + calibrations.length + " calibrations");
        }
        for (int c : channels) {
            if (c < 0 || c > 31) {
                throw new IllegalArgumentException("SSC-32 channel " + c + " is not in 0..31");
            }
        }
        this.link = link;
        this.channels = channels.clone();
        this.calibrations = calibrations.clone();
    }

    public void setReplyTimeout(int millis) {
        this.replyTimeoutMillis = millis;
    }

    /** The ASCII group move for the given pulse widths (µs) per channel and time (ms; 0 = none). */
    public static String groupMove(int[] channels, int[] micros, int timeMillis) {
        StringBuilder b = new StringBuilder();
        for (int i = 0; i < channels.length; i++) {
            if (micros[i] < 500 || micros[i] > 2500) {
                throw new IllegalArgumentException("SSC-32 pulse width " + micros[i] + " µs for channel " + channels[i]
                        + " is outside 500..2500");
            }
            if (i > 0) {
                b.append(' ');
            }
            b.append('#').append(channels[i]).append(" P").append(micros[i]);
        }
        if (timeMillis > 0) {
            b.append(" T").append(timeMillis);
        }
        return b.append('\r').toString();
    }

    /**
     * Moves the joints to {@code radians} (one per joint) so that all arrive after {@code timeMillis}.
     *
     * @throws IllegalArgumentException when an angle lies outside its servo's range
     */
    public void move(double[] radians, int timeMillis) throws SerialDeviceException {
        if (radians.length != channels.length) {
            throw new IllegalArgumentException(radians.length + " angles for " + channels.length + " joints");
        }
        int[] us = new int[radians.length];
        for (int i = 0; i < us.length; i++) {
            us[i] = (int) Math.round(calibrations[i].micros(radians[i]));
        }
        link.write(groupMove(channels, us, timeMillis).getBytes(StandardCharsets.US_ASCII));
    }

    /** Whether the last move still runs ({@code Q}). */
    public boolean isMoving() throws SerialDeviceException {
        link.discardInput();
        link.write("\rQ\r".getBytes(StandardCharsets.US_ASCII));
        byte[] r = SerialIo.readExactly(link, 1, replyTimeoutMillis, "SSC-32 move query (Q)");
        return switch (r[0]) {
            case '.' -> false;
            case '+' -> true;
            default -> throw new SerialDeviceException(String.format("SSC-32 move query (Q) on %s: reply 0x%02X is neither '.' nor '+'",
                    link.name(), r[0] & 0xFF));
        };
    }

    /**
     * Waits for the move to complete, asking {@code Q} every 20 ms.
     *
     * @throws SerialDeviceException when it still runs after {@code timeoutMillis}, or the controller fails
     */
    public void waitForCompletion(int timeoutMillis) throws SerialDeviceException {
        long deadline = System.nanoTime() + timeoutMillis * 1_000_000L;
        while (isMoving()) {
            if (System.nanoTime() > deadline) {
                throw new SerialDeviceException("SSC-32 on " + link.name() + ": the move still runs after " + timeoutMillis + " ms");
            }
            SerialIo.sleep(20);
        }
    }

    /** The joint angles from the pulse widths the controller reports ({@code QP}, 10 µs resolution). */
    public double[] angles() throws SerialDeviceException {
        StringBuilder q = new StringBuilder("\r");
        for (int c : channels) {
            q.append("QP ").append(c).append(' ');
        }
        q.setLength(q.length() - 1);
        q.append('\r');
        link.discardInput();
        link.write(q.toString().getBytes(StandardCharsets.US_ASCII));
        byte[] r = SerialIo.readExactly(link, channels.length, replyTimeoutMillis, "SSC-32 pulse query (QP)");
        double[] a = new double[channels.length];
        for (int i = 0; i < a.length; i++) {
            a[i] = calibrations[i].radians((r[i] & 0xFF) * 10.0);
        }
        return a;
    }

    /** The firmware version ({@code VER}), e.g. "SSC32-V2.50USB". */
    public String version() throws SerialDeviceException {
        link.discardInput();
        link.write("\rVER\r".getBytes(StandardCharsets.US_ASCII));
        byte[] buf = new byte[64];
        int n = 0;
        long deadline = System.nanoTime() + replyTimeoutMillis * 1_000_000L;
        while (n < buf.length) {
            int left = (int) ((deadline - System.nanoTime()) / 1_000_000);
            if (left <= 0) {
                break;
            }
            int got = link.read(buf, n, 1, left);
            if (got == 1 && buf[n] == '\r') {
                return new String(buf, 0, n, StandardCharsets.US_ASCII).trim();
            }
            n += got;
        }
        throw new SerialDeviceException("SSC-32 version query (VER) on " + link.name() + ": "
                + (n == 0 ? "no answer within " + replyTimeoutMillis + " ms at " + link.baudRate() + " baud (wrong baud rate?)"
                        : "no end of line after '" + new String(Arrays.copyOf(buf, n), StandardCharsets.US_ASCII) + "'"));
    }

    public SerialLink link() {
        return link;
    }

    @Override
    public void close() {
        link.close();
    }
}
