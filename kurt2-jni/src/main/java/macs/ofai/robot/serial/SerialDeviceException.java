package macs.ofai.robot.serial;

import java.io.IOException;
import java.io.Serial;

/**
 * A serial device failed: the port could not be opened, the peer went away, no answer came in
 * time, or a reply broke the protocol. The message names the port and what was expected.
 */
public class SerialDeviceException extends IOException {
    @Serial
    private static final long serialVersionUID = 1L;

    public SerialDeviceException(String message) {
        super(message);
    }

    public SerialDeviceException(String message, Throwable cause) {
        super(message, cause);
    }
}
