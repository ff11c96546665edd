package macs.ofai.robot.kurt2;

import java.io.IOException;
import java.io.Serial;

/**
 * A CAN operation failed. Carries the operation, the interface (where known), errno and errno's
 * symbolic name (e.g. {@code EAFNOSUPPORT} when the kernel has no CAN, {@code ENODEV} for no such
 * interface, {@code ENETDOWN} for an interface that is down, {@code ENOBUFS} for a full transmit
 * queue) and the system's text for it. Thrown by the JNI shim and, with the same errno values, by
 * the in-process backend.
 */
public class CanException extends IOException {
    @Serial
    private static final long serialVersionUID = 1L;

    /** Linux errno values the in-process backend reports (x86_64/generic numbering). */
    public static final int EBADF = 9;
    public static final int ENODEV = 19;
    public static final int EINVAL = 22;
    public static final int EAFNOSUPPORT = 97;
    public static final int ENETDOWN = 100;
    public static final int ENOBUFS = 105;

    private final String operation;
    private final String interfaceName;
    private final int errno;
    private final String errnoName;

    /** Called by the shim: {@code text} is strerror's text for {@code errno}. */
    public CanException(String operation, String interfaceName, int errno, String errnoName, String text) {
        super(message(operation, interfaceName, errno, errnoName, text));
        this.operation = operation;
        this.interfaceName = interfaceName;
        this.errno = errno;
        this.errnoName = errnoName;
    }

    private static String message(String operation, String interfaceName, int errno, String errnoName,
            String text) {
        StringBuilder b = new StringBuilder("CAN ").append(operation);
        if (interfaceName != null) {
            b.append(" on '").append(interfaceName).append('\'');
        }
        b.append(" failed: ").append(errnoName).append(" (errno ").append(errno).append("): ").append(text);
        if (errno == EAFNOSUPPORT) {
            b.append(" -- this kernel has no CAN support (CONFIG_CAN, module can/can-raw)");
        } else if (errno == ENODEV) {
            b.append(" -- no such CAN interface");
        } else if (errno == ENETDOWN) {
            b.append(" -- the interface is down (ip link set up ...)");
        } else if (errno == ENOBUFS) {
            b.append(" -- the transmit queue is full (is the bus connected and terminated?)");
        }
        return b.toString();
    }

    /** The failing operation, e.g. "socket(PF_CAN, SOCK_RAW, CAN_RAW)" or "write". */
    public String operation() {
        return operation;
    }

    /** The interface name, or null where the operation was on an open socket. */
    public String interfaceName() {
        return interfaceName;
    }

    /** errno as the kernel reported it. */
    public int errno() {
        return errno;
    }

    /** errno's symbolic name, e.g. "ENETDOWN". */
    public String errnoName() {
        return errnoName;
    }
}
