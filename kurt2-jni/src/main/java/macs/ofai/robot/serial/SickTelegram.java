package macs.ofai.robot.serial;

import java.util.Arrays;
import java.util.HexFormat;

/**
 * One LMS 200 telegram: STX 0x02, address (0x00 to the scanner, 0x80 from it), length (u16
 * little-endian: the command byte and the data, the scanner's status byte included in its
 * replies), command, data, CRC-16 little-endian over everything before it ({@link SickCrc}).
 *
 * @param address 0x00 host → scanner, 0x80 scanner → host
 * @param command the command (replies: request + 0x80)
 * @param data    the data after the command; in a reply its last byte is the scanner's status
 */
public record SickTelegram(int address, int command, byte[] data) {
    public static final int STX = 0x02;
    public static final int ACK = 0x06;
    public static final int NACK = 0x15;
    public static final int TO_SCANNER = 0x00;
    public static final int FROM_SCANNER = 0x80;
    /** The longest telegram body (command + data) the LMS 200 sends: 1 + 2 + 401·2 + status ... with margin. */
    public static final int MAX_LENGTH = 1024;

    public SickTelegram {
        if (address < 0 || address > 0xFF || command < 0 || command > 0xFF) {
            throw new IllegalArgumentException("telegram address 0x" + Integer.toHexString(address) + " / command 0x"
                    + Integer.toHexString(command) + " is not a byte");
        }
        if (data.length + 1 > MAX_LENGTH) {
            throw new IllegalArgumentException("telegram of " + (data.length + 1) + " bytes exceeds " + MAX_LENGTH);
        }
        data = data.clone();
    }

    @Override
    public byte[] data() {
        return data.clone();
    }

    /** Data byte {@code i} as 0..255. */
    public int u8(int i) {
        return data[i] & 0xFF;
    }

    /** Little-endian u16 of the data at {@code i}. */
    public int u16(int i) {
        return u8(i) | u8(i + 1) << 8;
    }

    /** The whole telegram with its CRC. */
    public byte[] encode() {
        int len = data.length + 1;
        byte[] t = new byte[4 + len + 2];
        t[0] = STX;
        t[1] = (byte) address;
        t[2] = (byte) len;
        t[3] = (byte) (len >> 8);
        t[4] = (byte) command;
        System.arraycopy(data, 0, t, 5, data.length);
        int crc = SickCrc.crc(t, 0, 4 + len);
        t[4 + len] = (byte) crc;
        t[5 + len] = (byte) (crc >> 8);
        return t;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof SickTelegram t && t.address == address && t.command == command && Arrays.equals(t.data, data);
    }

    @Override
    public int hashCode() {
        return (address * 31 + command) * 31 + Arrays.hashCode(data);
    }

    @Override
    public String toString() {
        return String.format("SickTelegram[adr 0x%02X cmd 0x%02X data %s]", address, command, HexFormat.of().formatHex(data));
    }
}
