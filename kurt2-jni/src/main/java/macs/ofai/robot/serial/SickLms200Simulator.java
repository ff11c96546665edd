package macs.ofai.robot.serial;

import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import java.util.function.IntSupplier;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * An LMS 200 at the other end of a serial port: it frames the host's telegrams (address 0x00),
 * answers NACK to a bad CRC and ACK + reply to a good one: mode switch 0x20 (0x24 stream,
 * 0x25 on request, 0x00 + "SICK_LMS" installation mode, baud codes 0x40/0x41/0x42/0x48, the new
 * rate taking effect after the reply), measured values 0x30, status 0x31, variant 0x3B; in mode
 * 0x24 it streams 0xB0 telegrams at {@value #STREAM_HZ} Hz. The ranges are a fixed synthetic scene
 * (a wall with a bump), in cm. It powers on at 9600 baud in mode 0x25 with the 180°/1° variant.
 *
 * <p>Faults for tests: {@link #corruptNextCrc()}, {@link #truncateNext(int)}, {@link #nackNext()}.
 * The baud rate is modelled with the host's rate, when given (a pty has none): while they differ
 * every byte is garbled both ways ({@link SerialDeviceSimulator}).
 */
public final class SickLms200Simulator extends SerialDeviceSimulator {
    private static final Logger LOG = LoggerFactory.getLogger(SickLms200Simulator.class);
    public static final int STREAM_HZ = 25;
    public static final int STATUS_OK = 0x10;
    public static final byte[] VERSION = "LMS200;30106".getBytes(StandardCharsets.US_ASCII);

    private final SickTelegramReader reader;
    private volatile int mode = SickLms200.MODE_ON_REQUEST;
    private volatile int angularRange = 180;
    private volatile int resolution = 100;
    private volatile boolean nackNext;
    private long scans;
    private long lastStream;
    private long requests;

    /**
     * A scanner on {@code port}.
     *
     * @param hostRate the host side's UART rate, for the baud model; null to take the line as always matched
     */
    public SickLms200Simulator(SerialLink port, IntSupplier hostRate) {
        super(port, hostRate, 9600, "sick-lms200-sim");
        this.reader = new SickTelegramReader(link, SickTelegram.TO_SCANNER);
        start();
    }

    /** The next telegram sent carries a wrong CRC. */
    public void corruptNextCrc() {
        faultNextReply(b -> {
            b[b.length - 1] ^= 0x5A;
            return b;
        });
    }

    /** The next telegram sent stops after {@code bytes} bytes (the rest is never sent). */
    public void truncateNext(int bytes) {
        faultNextReply(b -> Arrays.copyOf(b, Math.min(bytes, b.length)));
    }

    /** The next request is answered NACK, whatever its CRC. */
    public void nackNext() {
        nackNext = true;
    }

    public int mode() {
        return mode;
    }

    public synchronized long requests() {
        return requests;
    }

    /** One telegram of the host (or a short timeout), and the stream in mode 0x24. */
    @Override
    protected void serve() throws SerialDeviceException {
        try {
            SickTelegramReader.Item item = reader.next(mode == SickLms200.MODE_STREAM_ALL ? 5 : 50, false);
            if (item instanceof SickTelegramReader.Telegram(SickTelegram t)) {
                handle(t);
            }
            if (mode == SickLms200.MODE_STREAM_ALL && System.nanoTime() - lastStream > 1_000_000_000L / STREAM_HZ) {
                lastStream = System.nanoTime();
                send(scanTelegram());
            }
        } catch (SickException e) {
            if (e.kind() == SickException.Kind.CRC) {
                link.write(new byte[] {SickTelegram.NACK});
            }
            // A truncated request is dropped: the host times out and retries.
        }
    }

    @Override
    protected void portLost(SerialDeviceException e) {
        LOG.info("LMS 200 simulator on {}: {}", link.name(), e.getMessage());
    }

    private void handle(SickTelegram t) throws SerialDeviceException {
        synchronized (this) {
            requests++;
        }
        if (nackNext) {
            nackNext = false;
            link.write(new byte[] {SickTelegram.NACK});
            return;
        }
        byte[] d = t.data();
        switch (t.command()) {
            case SickLms200.CMD_MODE -> {
                if (d.length < 1) {
                    link.write(new byte[] {SickTelegram.NACK});
                    return;
                }
                int m = d[0] & 0xFF;
                int newRate = switch (m) {
                    case 0x42 -> 9600;
                    case 0x41 -> 19200;
                    case 0x40 -> 38400;
                    case 0x48 -> 500000;
                    default -> 0;
                };
                boolean ok;
                if (newRate != 0) {
                    ok = true;
                } else if (m == SickLms200.MODE_INSTALLATION) {
                    ok = Arrays.equals(Arrays.copyOfRange(d, 1, d.length), "SICK_LMS".getBytes(StandardCharsets.US_ASCII));
                } else {
                    ok = m == SickLms200.MODE_STREAM_ALL || m == SickLms200.MODE_ON_REQUEST;
                }
                if (ok && newRate == 0) {
                    mode = m;
                }
                ack();
                send(reply(0xA0, new byte[] {(byte) (ok ? 0 : 1)}));
                if (ok && newRate != 0) {
                    SerialIo.sleep(20); // the reply leaves at the old rate
                    setBaudRate(newRate);
                }
            }
            case SickLms200.CMD_MEASURED_VALUES -> {
                ack();
                send(scanTelegram());
            }
            case SickLms200.CMD_STATUS -> {
                ack();
                send(reply(0xB1, VERSION));
            }
            case SickLms200.CMD_VARIANT -> {
                if (d.length < 4) {
                    link.write(new byte[] {SickTelegram.NACK});
                    return;
                }
                int angle = (d[0] & 0xFF) | (d[1] & 0xFF) << 8;
                int res = (d[2] & 0xFF) | (d[3] & 0xFF) << 8;
                boolean ok = (angle == 180 && (res == 100 || res == 50)) || (angle == 100 && (res == 100 || res == 50 || res == 25));
                if (ok) {
                    angularRange = angle;
                    resolution = res;
                }
                ack();
                send(reply(0xBB, new byte[] {(byte) (ok ? 1 : 0), (byte) angularRange, (byte) (angularRange >> 8),
                    (byte) resolution, (byte) (resolution >> 8)}));
            }
            default -> link.write(new byte[] {SickTelegram.NACK});
        }
    }

    private void ack() throws SerialDeviceException {
        link.write(new byte[] {SickTelegram.ACK});
    }

    /** A reply telegram: data followed by the status byte. */
    private static SickTelegram reply(int command, byte[] data) {
        byte[] d = Arrays.copyOf(data, data.length + 1);
        d[data.length] = STATUS_OK;
        return new SickTelegram(SickTelegram.FROM_SCANNER, command, d);
    }

    /** The synthetic scene's range at {@code deg} degrees, in cm: a wall 2 m ahead with a 40 cm bump. */
    public static int sceneRangeCm(double deg) {
        double a = Math.toRadians(deg);
        double wall = 200.0 / Math.max(0.05, StrictMath.sin(a));
        double bump = Math.abs(deg - 90) < 10 ? 40 : 0;
        return (int) Math.min(8000, Math.round(wall - bump));
    }

    private SickTelegram scanTelegram() {
        int count = SickScan.valueCount(angularRange, resolution);
        byte[] d = new byte[2 + 2 * count + 1];
        d[0] = (byte) count;
        d[1] = (byte) (count >> 8); // units 0 = cm
        synchronized (this) {
            scans++;
        }
        for (int i = 0; i < count; i++) {
            double deg = (180 - angularRange) / 2.0 + i * resolution / 100.0;
            int r = sceneRangeCm(deg);
            d[2 + 2 * i] = (byte) r;
            d[3 + 2 * i] = (byte) ((r >> 8) & 0x1F);
        }
        d[d.length - 1] = STATUS_OK;
        return new SickTelegram(SickTelegram.FROM_SCANNER, SickLms200.REPLY_MEASURED_VALUES, d);
    }

    private void send(SickTelegram t) throws SerialDeviceException {
        reply(t.encode());
    }
}
