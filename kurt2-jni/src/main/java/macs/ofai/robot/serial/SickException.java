package macs.ofai.robot.serial;

import java.io.Serial;

/** An LMS 200 exchange failed; {@link #kind()} says how. */
public class SickException extends SerialDeviceException {
    @Serial
    private static final long serialVersionUID = 1L;

    /** How the exchange failed. */
    public enum Kind {
        /** A telegram's CRC did not match its bytes. */
        CRC,
        /** A telegram stopped before its length and CRC were complete. */
        TRUNCATED,
        /** The scanner answered NACK (0x15): it did not accept the request. */
        NACK,
        /** No ACK and no telegram came: wrong baud rate, scanner off or not connected. */
        NO_ANSWER,
        /** A telegram came that is not the expected reply, or the scanner refused the request. */
        BAD_REPLY
    }

    private final Kind kind;

    public SickException(Kind kind, String message) {
        super(message);
        this.kind = kind;
    }

    public Kind kind() {
        return kind;
    }
}
