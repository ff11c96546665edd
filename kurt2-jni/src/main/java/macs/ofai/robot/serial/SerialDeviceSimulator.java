package macs.ofai.robot.serial;

import java.util.function.IntSupplier;
import java.util.function.UnaryOperator;

/**
 * The common part of the serial device simulators ({@link SickLms200Simulator},
 * {@link MaestroSimulator}, {@link Ssc32Simulator}): the device's end of a port seen through a
 * {@link BaudLineModel} (bytes garbled both ways while the host's rate differs from the device's),
 * one serving thread that calls {@link #serve()} until the simulator is closed or the port goes
 * away, and a one-shot fault applied to the next reply (a test's truncated, garbled or corrupted
 * answer).
 */
abstract class SerialDeviceSimulator implements AutoCloseable {
    /** The port as the device's UART sees it. */
    protected final SerialLink link;
    private final BaudLineModel line;
    private final Thread thread;
    private volatile boolean running = true;
    private volatile UnaryOperator<byte[]> nextReplyFault;

    /**
     * A device on {@code port} at {@code baud}; its thread starts with {@link #start()}, which the
     * subclass calls once its own fields are set.
     *
     * @param hostRate the host side's UART rate for the baud model; null to take the line as always matched
     * @param name     the device's name for the thread, e.g. "maestro-sim"
     */
    protected SerialDeviceSimulator(SerialLink port, IntSupplier hostRate, int baud, String name) {
        this.line = new BaudLineModel(hostRate, baud);
        this.link = new GarbledLink(port, line);
        this.thread = new Thread(this::loop, name + "-" + port.name());
        this.thread.setDaemon(true);
    }

    /** Starts serving. */
    protected final void start() {
        thread.start();
    }

    /**
     * One round of the device: read what the host sent (with a short timeout), answer it, run the
     * device's own clock.
     *
     * @throws SerialDeviceException when the port is closed or the host went away (serving ends)
     */
    protected abstract void serve() throws SerialDeviceException;

    /** Called once when serving ends because the port failed while the simulator was running. */
    protected void portLost(SerialDeviceException e) {
    }

    private void loop() {
        while (running) {
            try {
                serve();
            } catch (SerialDeviceException e) {
                if (running) {
                    portLost(e);
                }
                return;
            }
        }
    }

    /** Writes a reply, after the pending one-shot fault, if any, has changed it. */
    protected final void reply(byte[] b) throws SerialDeviceException {
        UnaryOperator<byte[]> fault = nextReplyFault;
        if (fault != null) {
            nextReplyFault = null;
            b = fault.apply(b.clone());
        }
        link.write(b);
    }

    /** The next {@link #reply} goes out as {@code fault} makes it (from a copy of the bytes). */
    protected final void faultNextReply(UnaryOperator<byte[]> fault) {
        nextReplyFault = fault;
    }

    /** The device's current rate. */
    public int baudRate() {
        return line.deviceRate();
    }

    /** Sets the device's rate (as if it had been switched before). */
    public void setBaudRate(int baud) {
        line.setDeviceRate(baud);
    }

    /** Stops serving and closes the port. */
    @Override
    public void close() {
        running = false;
        try {
            thread.join(1000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        link.close();
    }
}
