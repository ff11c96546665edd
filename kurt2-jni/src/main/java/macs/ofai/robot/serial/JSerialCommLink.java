package macs.ofai.robot.serial;

import com.fazecast.jSerialComm.SerialPort;

/**
 * A {@link SerialLink} over jSerialComm: 8N1, no flow control, semi-blocking reads with a timeout.
 * A port whose peer went away (jSerialComm's read returns −1 or write returns 0 while the port
 * still says it is open) is reported as such, never as a silent timeout.
 */
public final class JSerialCommLink implements SerialLink {
    private final SerialPort port;
    private final String name;
    private int baud;
    private int currentTimeout = -1;

    private JSerialCommLink(SerialPort port, String name, int baud) {
        this.port = port;
        this.name = name;
        this.baud = baud;
    }

    /**
     * Opens {@code path} (a device such as /dev/ttyUSB0, or a pty) at {@code baud}, 8N1.
     *
     * @throws SerialDeviceException naming the port when it cannot be opened
     */
    public static JSerialCommLink open(String path, int baud) throws SerialDeviceException {
        SerialPort p;
        try {
            p = SerialPort.getCommPort(path);
        } catch (RuntimeException e) {
            throw new SerialDeviceException("serial port " + path + ": " + e.getMessage(), e);
        }
        p.setComPortParameters(baud, 8, SerialPort.ONE_STOP_BIT, SerialPort.NO_PARITY);
        p.setFlowControl(SerialPort.FLOW_CONTROL_DISABLED);
        if (!p.openPort()) {
            throw new SerialDeviceException("cannot open serial port " + path + " (error code "
                    + p.getLastErrorCode() + " at line " + p.getLastErrorLocation() + "): does it exist, and may this user open it?");
        }
        return new JSerialCommLink(p, path, baud);
    }

    @Override
    public String name() {
        return name;
    }

    @Override
    public synchronized void write(byte[] data) throws SerialDeviceException {
        checkOpen();
        int done = 0;
        while (done < data.length) {
            int n = port.writeBytes(data, data.length - done, done);
            if (n <= 0) {
                throw new SerialDeviceException("serial port " + name + ": write failed (" + n
                        + "): the device or the other end of the port went away");
            }
            done += n;
        }
    }

    @Override
    public int read(byte[] buf, int off, int max, int timeoutMillis) throws SerialDeviceException {
        checkOpen();
        int t = Math.max(1, timeoutMillis);
        if (t != currentTimeout) {
            port.setComPortTimeouts(SerialPort.TIMEOUT_READ_SEMI_BLOCKING, t, 0);
            currentTimeout = t;
        }
        int n = port.readBytes(buf, max, off);
        if (n < 0) {
            throw new SerialDeviceException("serial port " + name + ": read failed: the device or the other end of the port went away");
        }
        return n;
    }

    @Override
    public void discardInput() throws SerialDeviceException {
        checkOpen();
        // Not flushIOBuffers(): it would also drop output not yet sent (a command just written).
        byte[] junk = new byte[256];
        while (read(junk, 0, junk.length, 1) > 0) {
            // drain what the OS buffer still held
        }
    }

    @Override
    public void setBaudRate(int baud) throws SerialDeviceException {
        checkOpen();
        if (!port.setBaudRate(baud)) {
            throw new SerialDeviceException("serial port " + name + ": cannot set " + baud + " baud");
        }
        this.baud = baud;
    }

    @Override
    public int baudRate() {
        return baud;
    }

    private void checkOpen() throws SerialDeviceException {
        if (!port.isOpen()) {
            throw new SerialDeviceException("serial port " + name + " is closed");
        }
    }

    @Override
    public void close() {
        port.closePort();
    }

    @Override
    public String toString() {
        return "serial " + name + " @" + baud;
    }
}
