package macs.ofai.robot.kurt2;

import java.util.List;
import java.util.function.Consumer;

/**
 * A raw CAN socket bound to one bus, as the Kurt2 driver and simulator see it. Two backends:
 * {@link SocketCanBus} (Linux SocketCAN through the JNI shim) and {@link InProcessCanNetwork}'s
 * endpoints (for tests and the simulator in one JVM). Both follow SocketCAN's semantics: frames
 * sent are seen by every other socket on the bus (local loopback on by default), not by the sender
 * unless {@link #setReceiveOwnMessages(boolean)}; with no filter set every data frame passes; error
 * frames arrive only when {@link #setErrorFilter(int)} asks for them.
 *
 * <p>{@link #send} and {@link #receive} may be called from different threads; each from one
 * thread at a time.
 */
public interface CanBus extends AutoCloseable {
    /** The bus's name, e.g. "vcan0". */
    String name();

    /**
     * Sends a frame.
     *
     * @throws CanException with errno (ENETDOWN when the interface is down, ENOBUFS when the
     *                      transmit queue is full, EBADF when closed)
     */
    void send(CanFrame frame) throws CanException;

    /**
     * Waits up to {@code timeoutMillis} (negative: forever) for the next frame that passes the
     * filters.
     *
     * @return the frame, or null when none came in time
     * @throws CanException with errno when the socket fails (e.g. ENETDOWN) or is closed
     */
    CanFrame receive(int timeoutMillis) throws CanException;

    /**
     * Receives up to {@code count} frames, waiting at most {@code timeoutMillis} for each (0: only
     * what is waiting), and hands each to {@code sink}; stops at the first wait in vain.
     *
     * @return how many frames came
     * @throws CanException when a receive fails; the frames before it have been handed on
     */
    default int receive(int count, int timeoutMillis, Consumer<CanFrame> sink) throws CanException {
        int n = 0;
        while (n < count) {
            CanFrame f = receive(timeoutMillis);
            if (f == null) {
                break;
            }
            sink.accept(f);
            n++;
        }
        return n;
    }

    /**
     * How many frames for this socket were dropped because its receive queue was full (SocketCAN:
     * the kernel's SO_RXQ_OVFL count as of the last frame received).
     */
    long droppedFrames();

    /**
     * Asks for a receive queue of {@code bytes} (SocketCAN: SO_RCVBUFFORCE where permitted, else
     * SO_RCVBUF, capped by net.core.rmem_max).
     *
     * @return the size granted
     */
    int setReceiveBufferSize(int bytes) throws CanException;

    /** Replaces the receive filters; an empty list receives no data frames at all. */
    void setFilters(List<CanFilter> filters) throws CanException;

    /** Which error classes ({@code CAN_ERR_*} bits) arrive as error frames; 0 = none (default). */
    void setErrorFilter(int errorClassMask) throws CanException;

    /** Whether frames sent here reach the other sockets of this host (default on). */
    void setLoopback(boolean on) throws CanException;

    /** Whether this socket receives its own frames (default off; needs loopback). */
    void setReceiveOwnMessages(boolean on) throws CanException;

    /** Closes the socket; a closed bus refuses every operation with EBADF. Idempotent. */
    @Override
    void close() throws CanException;
}
