package macs.ofai.robot.serial;

import java.util.HexFormat;

/**
 * Frames LMS 200 telegrams out of a byte stream: hunts for STX followed by the expected address
 * and a plausible length, reads the body and the CRC, and checks it. A telegram with a wrong CRC
 * or cut short is reported ({@link SickException.Kind#CRC}, {@link SickException.Kind#TRUNCATED})
 * and the stream resynchronises: the hunt for the next STX restarts one byte after the bad
 * telegram's STX, so a real telegram hidden inside garbage is still found. ACK and NACK bytes
 * between telegrams are returned as such.
 */
final class SickTelegramReader {
    /** What {@link #next} found. */
    sealed interface Item {
    }

    record Ack() implements Item {
    }

    record Nack() implements Item {
    }

    record Telegram(SickTelegram telegram) implements Item {
    }

    private final SerialLink link;
    private final int address;
    private final byte[] buf = new byte[8192];
    private int start;
    private int end;
    private long discarded;

    SickTelegramReader(SerialLink link, int address) {
        this.link = link;
        this.address = address;
    }

    /** Bytes thrown away while hunting for telegrams. */
    long discarded() {
        return discarded;
    }

    void reset() {
        start = end = 0;
    }

    private boolean fill(long deadlineNanos) throws SerialDeviceException {
        if (start > 0 && end == buf.length) {
            System.arraycopy(buf, start, buf, 0, end - start);
            end -= start;
            start = 0;
        }
        if (end == buf.length) {
            // A full buffer without a telegram: drop the oldest half.
            discarded += buf.length / 2;
            System.arraycopy(buf, buf.length / 2, buf, 0, buf.length / 2);
            start = 0;
            end = buf.length / 2;
        }
        long left = (deadlineNanos - System.nanoTime()) / 1_000_000;
        if (left <= 0) {
            return false;
        }
        int n = link.read(buf, end, buf.length - end, (int) Math.min(left, Integer.MAX_VALUE));
        end += n;
        return n > 0;
    }

    /**
     * The next ACK, NACK or telegram, waiting until {@code timeoutMillis} has passed.
     *
     * @return the item, or null when nothing complete came in time
     * @throws SickException on a bad CRC or a telegram cut short (the stream is resynchronised)
     */
    Item next(int timeoutMillis, boolean acceptAckNack) throws SerialDeviceException {
        long deadline = System.nanoTime() + timeoutMillis * 1_000_000L;
        while (true) {
            // hunt
            while (start < end) {
                int b = buf[start] & 0xFF;
                if (b == SickTelegram.STX) {
                    break;
                }
                start++;
                if (acceptAckNack && b == SickTelegram.ACK) {
                    return new Ack();
                }
                if (acceptAckNack && b == SickTelegram.NACK) {
                    return new Nack();
                }
                discarded++;
            }
            if (end - start >= 4) {
                int adr = buf[start + 1] & 0xFF;
                int len = (buf[start + 2] & 0xFF) | (buf[start + 3] & 0xFF) << 8;
                if (adr != address || len < 1 || len > SickTelegram.MAX_LENGTH) {
                    start++; // not a telegram start after all
                    discarded++;
                    continue;
                }
                int total = 4 + len + 2;
                if (end - start >= total) {
                    int crc = SickCrc.crc(buf, start, 4 + len);
                    int got = (buf[start + 4 + len] & 0xFF) | (buf[start + 5 + len] & 0xFF) << 8;
                    if (crc != got) {
                        String head = HexFormat.of().formatHex(buf, start, start + Math.min(total, 12));
                        start++; // resynchronise after this STX
                        discarded++;
                        throw new SickException(SickException.Kind.CRC, String.format(
                                "LMS 200 on %s: CRC mismatch in a telegram of %d bytes (computed 0x%04X, received 0x%04X; starts %s)",
                                link.name(), total, crc, got, head));
                    }
                    byte[] data = new byte[len - 1];
                    System.arraycopy(buf, start + 5, data, 0, len - 1);
                    int cmd = buf[start + 4] & 0xFF;
                    start += total;
                    return new Telegram(new SickTelegram(adr, cmd, data));
                }
                if (!fill(deadline)) {
                    int have = end - start;
                    // A telegram that began and stopped: drop its STX and say so.
                    start++;
                    discarded++;
                    throw new SickException(SickException.Kind.TRUNCATED, String.format(
                            "LMS 200 on %s: truncated telegram: %d of %d bytes arrived within %d ms",
                            link.name(), have, total, timeoutMillis));
                }
                continue;
            }
            if (!fill(deadline)) {
                if (end > start) {
                    int have = end - start;
                    start = end;
                    discarded += have;
                    throw new SickException(SickException.Kind.TRUNCATED, String.format(
                            "LMS 200 on %s: truncated telegram: only %d header bytes arrived within %d ms",
                            link.name(), have, timeoutMillis));
                }
                return null;
            }
        }
    }
}
