package macs.ofai.robot.serial;

/**
 * A byte stream to one serial device, as the drivers and simulators see it. {@link JSerialCommLink}
 * is the real one. Reads never block longer than their timeout.
 */
public interface SerialLink extends AutoCloseable {
    /** The port's name, e.g. "/dev/ttyUSB0". */
    String name();

    /**
     * Writes all of {@code data}.
     *
     * @throws SerialDeviceException when the port is closed or the peer went away
     */
    void write(byte[] data) throws SerialDeviceException;

    /**
     * Reads up to {@code max} bytes into {@code buf} at {@code off}, waiting at most
     * {@code timeoutMillis} for the first one.
     *
     * @return the number read, 0 on timeout
     * @throws SerialDeviceException when the port is closed or the peer went away
     */
    int read(byte[] buf, int off, int max, int timeoutMillis) throws SerialDeviceException;

    /** Discards what has arrived and not been read. */
    void discardInput() throws SerialDeviceException;

    /** Sets the UART's rate. */
    void setBaudRate(int baud) throws SerialDeviceException;

    /** The UART's rate. */
    int baudRate();

    @Override
    void close();
}
