package macs.ofai.robot.kurt2;

import java.util.Arrays;
import java.util.HexFormat;

/**
 * One classic CAN frame: an 11-bit standard or 29-bit extended identifier, up to eight data bytes,
 * and the remote-transmission-request and error-frame flags (SocketCAN's {@code struct can_frame}).
 * The data array is copied in and out; a frame is immutable.
 *
 * <p>{@link #toString()} and {@link #parse(String)} use can-utils' notation ({@code 001#0002...},
 * {@code 12345678#..} for extended IDs, {@code 123#R} for a remote frame), so frames can be compared
 * with what {@code candump -L} prints and what {@code cansend} takes.
 *
 * @param id       the identifier without flags
 * @param extended whether {@code id} is a 29-bit extended identifier
 * @param rtr      remote transmission request
 * @param error    an error frame (id holds the error class bits)
 * @param data     the payload, 0 to 8 bytes (for a remote frame: the requested length, as zeros)
 */
public record CanFrame(int id, boolean extended, boolean rtr, boolean error, byte[] data) {
    /** Kernel flag bits of {@code canid_t}. */
    public static final int EFF_FLAG = 0x80000000;
    public static final int RTR_FLAG = 0x40000000;
    public static final int ERR_FLAG = 0x20000000;
    public static final int SFF_MASK = 0x000007FF;
    public static final int EFF_MASK = 0x1FFFFFFF;
    public static final int ERR_MASK = 0x1FFFFFFF;

    private static final HexFormat HEX = HexFormat.of().withUpperCase();

    /**
     * @throws IllegalArgumentException if the identifier does not fit 11 (standard) or 29 bits, or
     *                                  the data are longer than 8 bytes
     */
    public CanFrame {
        if (data == null) {
            throw new IllegalArgumentException("CAN frame data must not be null (use an empty array)");
        }
        if (data.length > 8) {
            throw new IllegalArgumentException("CAN frame 0x" + Integer.toHexString(id) + ": " + data.length
                    + " data bytes, at most 8");
        }
        int mask = error ? ERR_MASK : extended ? EFF_MASK : SFF_MASK;
        if ((id & ~mask) != 0) {
            throw new IllegalArgumentException("CAN identifier 0x" + Integer.toHexString(id) + " does not fit "
                    + (error ? "an error class" : extended ? "29 bits" : "11 bits (standard frame)"));
        }
        data = data.clone();
    }

    /** A standard-ID data frame. */
    public static CanFrame of(int id, byte... data) {
        return new CanFrame(id, false, false, false, data);
    }

    /** A standard-ID data frame from unsigned byte values (0..255 each). */
    public static CanFrame ofUnsigned(int id, int... bytes) {
        byte[] d = new byte[bytes.length];
        for (int i = 0; i < bytes.length; i++) {
            if (bytes[i] < 0 || bytes[i] > 255) {
                throw new IllegalArgumentException("byte " + i + " = " + bytes[i] + " is not in 0..255");
            }
            d[i] = (byte) bytes[i];
        }
        return of(id, d);
    }

    /** An extended-ID (29-bit) data frame. */
    public static CanFrame extended(int id, byte... data) {
        return new CanFrame(id, true, false, false, data);
    }

    /** A remote frame requesting {@code length} bytes. */
    public static CanFrame remote(int id, boolean extended, int length) {
        if (length < 0 || length > 8) {
            throw new IllegalArgumentException("remote frame length " + length + " is not in 0..8");
        }
        return new CanFrame(id, extended, true, false, new byte[length]);
    }

    /** An error frame of the given error class bits ({@code CAN_ERR_*}) and error data. */
    public static CanFrame errorFrame(int errorClass, byte... data) {
        return new CanFrame(errorClass, false, false, true, data);
    }

    /** The data (a copy). */
    @Override
    public byte[] data() {
        return data.clone();
    }

    /** The data length code. */
    public int length() {
        return data.length;
    }

    /** Data byte {@code i} as 0..255. */
    public int u8(int i) {
        return data[i] & 0xFF;
    }

    /** The identifier with the kernel's flag bits, as {@code struct can_frame.can_id}. */
    public int kernelId() {
        int k = id;
        if (error) {
            k |= ERR_FLAG;
        } else if (extended) {
            k |= EFF_FLAG;
        }
        if (rtr) {
            k |= RTR_FLAG;
        }
        return k;
    }

    /** The frame for a kernel {@code can_id} (with flags) and payload. */
    public static CanFrame fromKernel(int kernelId, byte[] data, int length) {
        boolean err = (kernelId & ERR_FLAG) != 0;
        boolean eff = (kernelId & EFF_FLAG) != 0;
        boolean rtr = (kernelId & RTR_FLAG) != 0;
        int id = err ? kernelId & ERR_MASK : eff ? kernelId & EFF_MASK : kernelId & SFF_MASK;
        return new CanFrame(id, eff && !err, rtr, err, Arrays.copyOf(data, length));
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof CanFrame f && f.id == id && f.extended == extended && f.rtr == rtr
                && f.error == error && Arrays.equals(f.data, data);
    }

    @Override
    public int hashCode() {
        return 31 * kernelId() + Arrays.hashCode(data);
    }

    /** can-utils notation: {@code 001#00020000FFFF0001}, {@code 1ABCDEF0#11}, {@code 123#R}. */
    @Override
    public String toString() {
        String idText = error || extended ? String.format("%08X", error ? id | ERR_FLAG : id)
                : String.format("%03X", id);
        if (rtr) {
            return idText + "#R" + (data.length > 0 ? Integer.toString(data.length) : "");
        }
        return idText + "#" + HEX.formatHex(data);
    }

    /**
     * Parses can-utils notation (as {@link #toString()} prints and {@code cansend} takes): three hex
     * digits for a standard ID, eight for an extended one (an error frame when bit 29 is set);
     * {@code R} for a remote frame; data bytes as hex pairs, optionally separated by dots.
     *
     * @throws IllegalArgumentException naming the text when it is not a frame
     */
    public static CanFrame parse(String text) {
        int hash = text.indexOf('#');
        if (hash != 3 && hash != 8) {
            throw new IllegalArgumentException("'" + text + "' is not a CAN frame (expected III#DATA or IIIIIIII#DATA)");
        }
        try {
            int id = Integer.parseUnsignedInt(text.substring(0, hash), 16);
            String rest = text.substring(hash + 1);
            boolean ext = hash == 8;
            if (rest.startsWith("R")) {
                int len = rest.length() > 1 ? Integer.parseInt(rest.substring(1)) : 0;
                return remote(ext ? id & EFF_MASK : id, ext, len);
            }
            byte[] data = HEX.parseHex(rest.replace(".", ""));
            if (ext && (id & ERR_FLAG) != 0) {
                return errorFrame(id & ERR_MASK, data);
            }
            return new CanFrame(id, ext, false, false, data);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("'" + text + "' is not a CAN frame: " + e.getMessage(), e);
        }
    }
}
