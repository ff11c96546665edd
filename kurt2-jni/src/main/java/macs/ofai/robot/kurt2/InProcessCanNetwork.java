package macs.ofai.robot.kurt2;

import java.util.ArrayDeque;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.locks.Condition;
import java.util.concurrent.locks.ReentrantLock;

/**
 * A CAN bus inside one JVM, with SocketCAN's socket semantics (filters, loopback, own messages,
 * error filter), for tests and for running the Kurt2 simulator against the driver without a
 * kernel. {@link #setDown(boolean)} takes the bus down as an unplugged adapter would: every send and
 * receive then fails with ENETDOWN, as on a real interface that went down.
 *
 * <p>Each endpoint's receive queue holds {@link #QUEUE_CAPACITY} frames (or what
 * {@link CanBus#setReceiveBufferSize} asks); further frames are dropped and counted for that
 * endpoint, as the kernel drops on a full socket buffer.
 */
public final class InProcessCanNetwork {
    /** Frames a receiving endpoint holds before it drops. */
    public static final int QUEUE_CAPACITY = 4096;

    private final String name;
    private final List<Endpoint> endpoints = new CopyOnWriteArrayList<>();
    private volatile boolean down;

    /** A bus named {@code name} (e.g. "sim0"). */
    public InProcessCanNetwork(String name) {
        this.name = name;
    }

    /** A new socket on this bus. */
    public CanBus open() {
        Endpoint e = new Endpoint();
        endpoints.add(e);
        return e;
    }

    /** Takes the bus down (sends and receives fail with ENETDOWN) or brings it back up. */
    public void setDown(boolean down) {
        this.down = down;
        for (Endpoint e : endpoints) {
            e.wake();
        }
    }

    /** Whether the bus is down. */
    public boolean isDown() {
        return down;
    }

    private CanException netDown(String operation) {
        return new CanException(operation, name, CanException.ENETDOWN, "ENETDOWN", "Network is down");
    }

    private final class Endpoint implements CanBus {
        private final ReentrantLock lock = new ReentrantLock();
        private final Condition arrived = lock.newCondition();
        private final ArrayDeque<CanFrame> queue = new ArrayDeque<>();
        private volatile List<CanFilter> filters = null; // null = pass every data frame
        private volatile int errorMask;
        private volatile boolean loopback = true;
        private volatile boolean ownMessages;
        private volatile boolean closed;
        private volatile int capacity = QUEUE_CAPACITY;
        private long dropped;

        @Override
        public String name() {
            return name;
        }

        private void checkOpen(String operation) throws CanException {
            if (closed) {
                throw new CanException(operation + " (socket closed)", name, CanException.EBADF, "EBADF",
                        "Bad file descriptor");
            }
        }

        @Override
        public void send(CanFrame frame) throws CanException {
            checkOpen("write");
            if (down) {
                throw netDown("write");
            }
            if (!loopback) {
                return; // no other node on an in-process bus but the local sockets
            }
            for (Endpoint e : endpoints) {
                if (e != this || ownMessages) {
                    e.deliver(frame);
                }
            }
        }

        private boolean passes(CanFrame f) {
            if (f.error()) {
                return (f.id() & errorMask) != 0;
            }
            List<CanFilter> fs = filters;
            if (fs == null) {
                return true;
            }
            for (CanFilter filter : fs) {
                if (filter.matches(f)) {
                    return true;
                }
            }
            return false;
        }

        void deliver(CanFrame f) {
            if (closed || !passes(f)) {
                return;
            }
            lock.lock();
            try {
                if (queue.size() < capacity) {
                    queue.add(f);
                    arrived.signal();
                } else {
                    dropped++;
                }
            } finally {
                lock.unlock();
            }
        }

        void wake() {
            lock.lock();
            try {
                arrived.signalAll();
            } finally {
                lock.unlock();
            }
        }

        @Override
        public CanFrame receive(int timeoutMillis) throws CanException {
            long deadline = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(Math.max(timeoutMillis, 0));
            lock.lock();
            try {
                while (true) {
                    checkOpen("read");
                    // Frames queued before the bus went down are still read first, as from a kernel socket.
                    CanFrame f = queue.poll();
                    if (f != null) {
                        return f;
                    }
                    if (down) {
                        throw netDown("read");
                    }
                    if (timeoutMillis < 0) {
                        arrived.await();
                    } else {
                        long left = deadline - System.nanoTime();
                        if (left <= 0) {
                            return null;
                        }
                        arrived.awaitNanos(left);
                    }
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new CanException("read (interrupted)", name, 4, "EINTR", "Interrupted system call");
            } finally {
                lock.unlock();
            }
        }

        @Override
        public long droppedFrames() {
            lock.lock();
            try {
                return dropped;
            } finally {
                lock.unlock();
            }
        }

        /** The queue holds bytes / 16 frames (at least 16): a can_frame is 16 bytes. */
        @Override
        public int setReceiveBufferSize(int bytes) throws CanException {
            checkOpen("setsockopt(SO_RCVBUF)");
            capacity = Math.max(16, bytes / 16);
            return capacity * 16;
        }

        @Override
        public void setFilters(List<CanFilter> filters) throws CanException {
            checkOpen("setsockopt(CAN_RAW_FILTER)");
            this.filters = List.copyOf(filters);
        }

        @Override
        public void setErrorFilter(int errorClassMask) throws CanException {
            checkOpen("setsockopt(CAN_RAW_ERR_FILTER)");
            this.errorMask = errorClassMask;
        }

        @Override
        public void setLoopback(boolean on) throws CanException {
            checkOpen("setsockopt(CAN_RAW_LOOPBACK)");
            this.loopback = on;
        }

        @Override
        public void setReceiveOwnMessages(boolean on) throws CanException {
            checkOpen("setsockopt(CAN_RAW_RECV_OWN_MSGS)");
            this.ownMessages = on;
        }

        @Override
        public void close() {
            closed = true;
            endpoints.remove(this);
            wake();
        }

        @Override
        public String toString() {
            return "in-process CAN " + name;
        }
    }
}
