package macs.ofai.robot.kurt2;

import java.io.Serial;

/** A CAN frame with a Kurt2 identifier does not have that frame's layout; the message names it. */
public class Kurt2ProtocolException extends RuntimeException {
    @Serial
    private static final long serialVersionUID = 1L;

    public Kurt2ProtocolException(String message) {
        super(message);
    }
}
