package macs.ofai.robot.kurt2;

/**
 * The JNI shim's entry points ({@code src/main/c/socketcan.c}) over raw file descriptors. Every
 * method throws {@link CanException} with errno when the system call fails; identifiers are in the
 * kernel's encoding ({@link CanFrame#kernelId()}).
 */
final class SocketCanNative {
    static {
        NativeLibrary.load();
    }

    private SocketCanNative() {
    }

    /**
     * socket(PF_CAN, SOCK_RAW, CAN_RAW) bound to {@code interfaceName}, with a receive buffer of
     * {@code receiveBuffer} bytes set before the bind (0: the system default); the descriptor.
     */
    static native int open(String interfaceName, int receiveBuffer) throws CanException;

    static native void setLoopback(int fd, boolean on) throws CanException;

    static native void setReceiveOwnMessages(int fd, boolean on) throws CanException;

    static native void setErrorFilter(int fd, int mask) throws CanException;

    static native void setFilters(int fd, int[] ids, int[] masks) throws CanException;

    static native void send(int fd, int kernelId, byte[] data, int length) throws CanException;

    /**
     * -1 on timeout, else (length &lt;&lt; 32) | (kernel id as unsigned); data into {@code data}, the
     * kernel's cumulative count of dropped frames into {@code dropped[0]}.
     */
    static native long receive(int fd, byte[] data, int[] dropped, int timeoutMillis) throws CanException;

    /** Asks for a receive buffer of {@code bytes}; the size the kernel granted. */
    static native int setReceiveBufferSize(int fd, int bytes) throws CanException;

    static native void close(int fd) throws CanException;

    /** errno's number for a symbolic name, -1 when unknown. */
    static native long errnoOf(String name);
}
