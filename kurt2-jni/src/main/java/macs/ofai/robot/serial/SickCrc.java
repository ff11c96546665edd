package macs.ofai.robot.serial;

/**
 * SICK's CRC-16 of the LMS 200 telegrams: start at 0; for each byte form the pair
 * (previous byte << 8 | byte); shift the CRC left by one, xor-ing 0x8005 when bit 15 was set; then
 * xor the pair in. Sent little-endian after the telegram.
 */
public final class SickCrc {
    private SickCrc() {
    }

    /** The CRC of {@code length} bytes of {@code data} from {@code offset}. */
    public static int crc(byte[] data, int offset, int length) {
        int crc = 0;
        int prev = 0;
        for (int i = offset; i < offset + length; i++) {
            int b = data[i] & 0xFF;
            int pair = (prev << 8) | b;
            prev = b;
            if ((crc & 0x8000) != 0) {
                crc = ((crc & 0x7FFF) << 1) ^ 0x8005;
            } else {
                crc = (crc << 1) & 0xFFFF;
            }
            crc ^= pair;
        }
        return crc & 0xFFFF;
    }

    /** The CRC of all of {@code data}. */
    public static int crc(byte[] data) {
        return crc(data, 0, data.length);
    }
}
