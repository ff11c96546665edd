package macs.ofai.robot.kurt2;

import java.util.List;

/**
 * A Linux SocketCAN raw socket bound to one interface ({@code can0}, {@code vcan0}), through the
 * JNI shim. Opening fails with {@link CanException} naming errno: EAFNOSUPPORT where the kernel has
 * no CAN, ENODEV for no such interface, ENETDOWN for an interface that is down.
 */
public final class SocketCanBus implements CanBus {
    private final String name;
    private final byte[] receiveBuffer = new byte[8];
    private final int[] dropped = new int[1];
    private volatile int fd;

    private SocketCanBus(String name, int fd) {
        this.name = name;
        this.fd = fd;
    }

    /**
     * Opens a raw CAN socket bound to {@code interfaceName}.
     *
     * @throws CanException          with errno when the socket cannot be made or bound
     * @throws UnsatisfiedLinkError  when the shim cannot be loaded on this platform
     */
    public static SocketCanBus open(String interfaceName) throws CanException {
        return open(interfaceName, 0);
    }

    /**
     * Opens a raw CAN socket bound to {@code interfaceName} whose receive buffer of
     * {@code receiveBufferBytes} (SO_RCVBUFFORCE where permitted, else SO_RCVBUF) is set before the
     * bind, so that a busy bus cannot overflow the default queue before the owner starts reading.
     *
     * @throws CanException with errno when the socket cannot be made, sized or bound
     */
    public static SocketCanBus open(String interfaceName, int receiveBufferBytes) throws CanException {
        if (interfaceName == null || interfaceName.isBlank()) {
            throw new IllegalArgumentException("a CAN interface name is required (e.g. can0)");
        }
        return new SocketCanBus(interfaceName, SocketCanNative.open(interfaceName, Math.max(0, receiveBufferBytes)));
    }

    @Override
    public String name() {
        return name;
    }

    private int fd(String operation) throws CanException {
        int f = fd;
        if (f < 0) {
            throw new CanException(operation + " (socket closed)", name, CanException.EBADF, "EBADF",
                    "Bad file descriptor");
        }
        return f;
    }

    @Override
    public void send(CanFrame frame) throws CanException {
        SocketCanNative.send(fd("write"), frame.kernelId(), frame.data(), frame.length());
    }

    @Override
    public CanFrame receive(int timeoutMillis) throws CanException {
        synchronized (receiveBuffer) {
            long r = SocketCanNative.receive(fd("recvmsg"), receiveBuffer, dropped, timeoutMillis);
            if (r == -1) {
                return null;
            }
            return CanFrame.fromKernel((int) r, receiveBuffer, (int) (r >>> 32));
        }
    }

    @Override
    public long droppedFrames() {
        synchronized (receiveBuffer) {
            return dropped[0] & 0xFFFFFFFFL;
        }
    }

    @Override
    public int setReceiveBufferSize(int bytes) throws CanException {
        return SocketCanNative.setReceiveBufferSize(fd("setsockopt(SO_RCVBUF)"), bytes);
    }

    @Override
    public void setFilters(List<CanFilter> filters) throws CanException {
        int[] ids = new int[filters.size()];
        int[] masks = new int[filters.size()];
        for (int i = 0; i < ids.length; i++) {
            ids[i] = filters.get(i).kernelId();
            masks[i] = filters.get(i).mask();
        }
        SocketCanNative.setFilters(fd("setsockopt(CAN_RAW_FILTER)"), ids, masks);
    }

    @Override
    public void setErrorFilter(int errorClassMask) throws CanException {
        SocketCanNative.setErrorFilter(fd("setsockopt(CAN_RAW_ERR_FILTER)"), errorClassMask);
    }

    @Override
    public void setLoopback(boolean on) throws CanException {
        SocketCanNative.setLoopback(fd("setsockopt(CAN_RAW_LOOPBACK)"), on);
    }

    @Override
    public void setReceiveOwnMessages(boolean on) throws CanException {
        SocketCanNative.setReceiveOwnMessages(fd("setsockopt(CAN_RAW_RECV_OWN_MSGS)"), on);
    }

    @Override
    public synchronized void close() throws CanException {
        int f = fd;
        if (f >= 0) {
            fd = -1;
            SocketCanNative.close(f);
        }
    }

    @Override
    public String toString() {
        return "SocketCAN " + name;
    }
}
