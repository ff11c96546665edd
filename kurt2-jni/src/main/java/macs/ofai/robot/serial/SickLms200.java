package macs.ofai.robot.serial;

import java.nio.charset.StandardCharsets;

/**
 * The SICK LMS 200 laser scanner over a serial link: telegram framing, SICK's CRC, ACK/NACK,
 * mode switching, baud switching, the angular variant, and the decoding of measured values into
 * {@link SickScan}s, on request (mode 0x25) or streamed (mode 0x24).
 *
 * <p>Every request waits at most {@link #ackTimeoutMillis} for the ACK and
 * {@link #replyTimeoutMillis} for the reply; every failure is a {@link SickException} saying what
 * went wrong (CRC, truncated telegram, NACK, no answer: wrong baud rate?), after which the stream
 * is resynchronised and the next exchange works. Not thread-safe.
 */
public final class SickLms200 implements AutoCloseable {
    /** The rates the LMS 200 speaks, the power-on rate first. */
    public static final int[] BAUD_RATES = {9600, 19200, 38400, 500000};
    public static final int MODE_INSTALLATION = 0x00;
    public static final int MODE_STREAM_ALL = 0x24;
    public static final int MODE_ON_REQUEST = 0x25;
    public static final int CMD_MODE = 0x20;
    public static final int CMD_MEASURED_VALUES = 0x30;
    public static final int CMD_STATUS = 0x31;
    public static final int CMD_VARIANT = 0x3B;
    public static final int REPLY_MEASURED_VALUES = 0xB0;

    private final SerialLink link;
    private final SickTelegramReader reader;
    private int ackTimeoutMillis = 300;
    private int replyTimeoutMillis = 1000;
    private int angularRange = 180;
    private int resolution = 100;
    private boolean streaming;

    /** A driver on {@code link} (opened at the scanner's current rate, 9600 after power-on). */
    public SickLms200(SerialLink link) {
        this.link = link;
        this.reader = new SickTelegramReader(link, SickTelegram.FROM_SCANNER);
    }

    /** Sets how long to wait for ACK and for the reply. */
    public void setTimeouts(int ackMillis, int replyMillis) {
        this.ackTimeoutMillis = ackMillis;
        this.replyTimeoutMillis = replyMillis;
    }

    /** The baud code of mode switch 0x20 for {@code baud}. */
    public static int baudCode(int baud) {
        return switch (baud) {
            case 9600 -> 0x42;
            case 19200 -> 0x41;
            case 38400 -> 0x40;
            case 500000 -> 0x48;
            default -> throw new IllegalArgumentException(baud + " baud is not an LMS 200 rate (9600, 19200, 38400, 500000)");
        };
    }

    /**
     * Sends a request and returns the reply (command + 0x80).
     *
     * @throws SickException NACK, NO_ANSWER (no ACK in time: wrong baud rate, scanner off), CRC or
     *                       TRUNCATED (the reply was damaged), BAD_REPLY (another telegram came)
     */
    public SickTelegram request(int command, byte[] data) throws SerialDeviceException {
        if (!streaming) {
            link.discardInput();
            reader.reset();
        }
        link.write(new SickTelegram(SickTelegram.TO_SCANNER, command, data).encode());
        long ackDeadline = System.nanoTime() + ackTimeoutMillis * 1_000_000L;
        boolean acked = false;
        while (!acked) {
            int left = (int) ((ackDeadline - System.nanoTime()) / 1_000_000);
            SickTelegramReader.Item item = left <= 0 ? null : reader.next(left, true);
            switch (item) {
                case null -> throw new SickException(SickException.Kind.NO_ANSWER, String.format(
                        "LMS 200 on %s: no ACK to command 0x%02X within %d ms at %d baud (wrong baud rate? scanner off or not connected?)",
                        link.name(), command, ackTimeoutMillis, link.baudRate()));
                case SickTelegramReader.Nack n -> throw new SickException(SickException.Kind.NACK, String.format(
                        "LMS 200 on %s: NACK to command 0x%02X (the scanner did not accept the telegram)", link.name(), command));
                case SickTelegramReader.Ack a -> acked = true;
                case SickTelegramReader.Telegram t -> {
                    // A streamed scan before the ACK: skip it.
                }
            }
        }
        long replyDeadline = System.nanoTime() + replyTimeoutMillis * 1_000_000L;
        while (true) {
            int left = (int) ((replyDeadline - System.nanoTime()) / 1_000_000);
            SickTelegramReader.Item item = left <= 0 ? null : reader.next(left, false);
            if (item == null) {
                throw new SickException(SickException.Kind.NO_ANSWER, String.format(
                        "LMS 200 on %s: ACK but no reply to command 0x%02X within %d ms", link.name(), command, replyTimeoutMillis));
            }
            if (item instanceof SickTelegramReader.Telegram(SickTelegram t)) {
                if (t.command() == (command | 0x80)) {
                    return t;
                }
                if (!(streaming && t.command() == REPLY_MEASURED_VALUES)) {
                    throw new SickException(SickException.Kind.BAD_REPLY, String.format(
                            "LMS 200 on %s: reply 0x%02X to command 0x%02X (expected 0x%02X)", link.name(), t.command(), command,
                            command | 0x80));
                }
            }
        }
    }

    /**
     * Switches the operating mode (0x24 stream, 0x25 on request; 0x00 installation mode with the
     * password "SICK_LMS").
     *
     * @throws SickException when the scanner refuses (reply byte not 0) or the exchange fails
     */
    public void setMode(int mode) throws SerialDeviceException {
        byte[] data = mode == MODE_INSTALLATION ? concat(new byte[] {0}, "SICK_LMS".getBytes(StandardCharsets.US_ASCII))
                : new byte[] {(byte) mode};
        SickTelegram r = request(CMD_MODE, data);
        if (r.data().length < 1 || r.u8(0) != 0) {
            throw new SickException(SickException.Kind.BAD_REPLY, String.format(
                    "LMS 200 on %s: mode switch to 0x%02X refused (reply %s)", link.name(), mode, r));
        }
        streaming = mode == MODE_STREAM_ALL;
    }

    /**
     * Switches the baud rate: the request at the old rate, the reply, then the UART changes and
     * 250 ms pass before the next telegram.
     */
    public void setBaudRate(int baud) throws SerialDeviceException {
        int code = baudCode(baud);
        SickTelegram r = request(CMD_MODE, new byte[] {(byte) code});
        if (r.data().length < 1 || r.u8(0) != 0) {
            throw new SickException(SickException.Kind.BAD_REPLY, String.format(
                    "LMS 200 on %s: baud switch to %d refused (reply %s)", link.name(), baud, r));
        }
        link.setBaudRate(baud);
        SerialIo.sleep(250);
        link.discardInput();
        reader.reset();
    }

    /**
     * Finds the scanner's rate by asking for its status at each rate in turn.
     *
     * @return the rate that answered (the link is left at it)
     * @throws SickException NO_ANSWER when no rate answered
     */
    public int detectBaudRate() throws SerialDeviceException {
        int ack = ackTimeoutMillis;
        ackTimeoutMillis = Math.min(ack, 200);
        try {
            for (int baud : BAUD_RATES) {
                link.setBaudRate(baud);
                try {
                    status();
                    return baud;
                } catch (SickException e) {
                    // not this rate
                }
            }
        } finally {
            ackTimeoutMillis = ack;
        }
        throw new SickException(SickException.Kind.NO_ANSWER, "LMS 200 on " + link.name()
                + ": no answer at any of 9600, 19200, 38400, 500000 baud (scanner off or not connected?)");
    }

    /** The status telegram's data (0x31 → 0xB1), the version text first. */
    public byte[] status() throws SerialDeviceException {
        return request(CMD_STATUS, new byte[0]).data();
    }

    /**
     * Sets the angular range (100 or 180 degrees) and resolution (100, 50 or 25 hundredths of a degree).
     *
     * @throws SickException when the scanner refuses the combination
     */
    public void setVariant(int angle, int resolution) throws SerialDeviceException {
        SickTelegram r = request(CMD_VARIANT, new byte[] {(byte) angle, (byte) (angle >> 8), (byte) resolution,
            (byte) (resolution >> 8)});
        if (r.data().length < 5 || r.u8(0) != 1) {
            throw new SickException(SickException.Kind.BAD_REPLY, String.format(
                    "LMS 200 on %s: variant %d°/%.2f° refused (reply %s)", link.name(), angle, resolution / 100.0, r));
        }
        this.angularRange = r.u16(1);
        this.resolution = r.u16(3);
    }

    /** One scan on request (mode 0x25). */
    public SickScan requestScan() throws SerialDeviceException {
        return decodeScan(request(CMD_MEASURED_VALUES, new byte[] {0x01}));
    }

    /** Starts streaming (mode 0x24); read the scans with {@link #nextScan(int)}. */
    public void startStreaming() throws SerialDeviceException {
        setMode(MODE_STREAM_ALL);
    }

    /** Stops streaming (mode 0x25). */
    public void stopStreaming() throws SerialDeviceException {
        setMode(MODE_ON_REQUEST);
    }

    /**
     * The next streamed scan.
     *
     * @return the scan, or null when none came within {@code timeoutMillis}
     * @throws SickException CRC or TRUNCATED for a damaged telegram (the next call resynchronises)
     */
    public SickScan nextScan(int timeoutMillis) throws SerialDeviceException {
        long deadline = System.nanoTime() + timeoutMillis * 1_000_000L;
        while (true) {
            int left = (int) ((deadline - System.nanoTime()) / 1_000_000);
            if (left <= 0) {
                return null;
            }
            SickTelegramReader.Item item = reader.next(left, false);
            if (item == null) {
                return null;
            }
            if (item instanceof SickTelegramReader.Telegram(SickTelegram t) && t.command() == REPLY_MEASURED_VALUES) {
                return decodeScan(t);
            }
        }
    }

    /**
     * Decodes a measured-values reply (0xB0) for the current variant: u16 count word (bits 0–9
     * count, 14–15 units), count values u16 little-endian, the status byte.
     *
     * @throws SickException BAD_REPLY when the telegram's length does not match its count
     */
    public SickScan decodeScan(SickTelegram t) throws SickException {
        return decodeMeasuredValues(t, angularRange, resolution, link.name());
    }

    /**
     * Decodes a measured-values telegram (0xB0) for a scanner set to {@code angularRange} /
     * {@code resolution}; where the count does not fit that variant, the variant is inferred from it.
     *
     * @throws SickException BAD_REPLY naming {@code port} when the telegram is not measured values or its length does not match its count
     */
    public static SickScan decodeMeasuredValues(SickTelegram t, int angularRange, int resolution, String port)
            throws SickException {
        if (t.command() != REPLY_MEASURED_VALUES) {
            throw new SickException(SickException.Kind.BAD_REPLY, String.format("LMS 200 on %s: telegram 0x%02X is not measured values",
                    port, t.command()));
        }
        byte[] d = t.data();
        if (d.length < 3) {
            throw new SickException(SickException.Kind.BAD_REPLY, "LMS 200 on " + port + ": measured values of "
                    + d.length + " bytes");
        }
        int word = t.u16(0);
        int count = word & 0x3FF;
        int units = word >> 14 & 3;
        if (d.length != 2 + 2 * count + 1) {
            throw new SickException(SickException.Kind.BAD_REPLY, String.format(
                    "LMS 200 on %s: measured values say %d values but carry %d data bytes", port, count, d.length));
        }
        int[] raw = new int[count];
        int[] flags = new int[count];
        for (int i = 0; i < count; i++) {
            int lo = d[2 + 2 * i] & 0xFF;
            int hi = d[3 + 2 * i] & 0xFF;
            raw[i] = lo + 256 * (hi & 0x1F);
            flags[i] = hi >> 5;
        }
        int range = angularRange;
        int res = resolution;
        if (SickScan.valueCount(range, res) != count) {
            // The scanner's variant changed without us (or power-cycled): infer it from the count.
            for (int[] v : new int[][] {{180, 100}, {180, 50}, {100, 100}, {100, 50}, {100, 25}}) {
                if (SickScan.valueCount(v[0], v[1]) == count) {
                    range = v[0];
                    res = v[1];
                }
            }
        }
        return new SickScan(System.currentTimeMillis(), range, res, units, raw, flags, d[d.length - 1] & 0xFF);
    }

    /** Bytes the framer threw away while resynchronising. */
    public long discardedBytes() {
        return reader.discarded();
    }

    public SerialLink link() {
        return link;
    }

    private static byte[] concat(byte[] a, byte[] b) {
        byte[] c = new byte[a.length + b.length];
        System.arraycopy(a, 0, c, 0, a.length);
        System.arraycopy(b, 0, c, a.length, b.length);
        return c;
    }

    @Override
    public void close() {
        link.close();
    }
}
