package macs.ofai.robot.serial;

/** A simulator's view of its port through a {@link BaudLineModel}: bytes garbled both ways while the rates differ. */
final class GarbledLink implements SerialLink {
    private final SerialLink link;
    private final BaudLineModel line;

    GarbledLink(SerialLink link, BaudLineModel line) {
        this.link = link;
        this.line = line;
    }

    @Override
    public String name() {
        return link.name();
    }

    @Override
    public void write(byte[] data) throws SerialDeviceException {
        link.write(line.carry(data));
    }

    @Override
    public int read(byte[] buf, int off, int max, int timeoutMillis) throws SerialDeviceException {
        int n = link.read(buf, off, max, timeoutMillis);
        if (n > 0 && !line.matched()) {
            byte[] part = new byte[n];
            System.arraycopy(buf, off, part, 0, n);
            System.arraycopy(line.carry(part), 0, buf, off, n);
        }
        return n;
    }

    @Override
    public void discardInput() throws SerialDeviceException {
        link.discardInput();
    }

    @Override
    public void setBaudRate(int baud) throws SerialDeviceException {
        line.setDeviceRate(baud);
        link.setBaudRate(baud);
    }

    @Override
    public int baudRate() {
        return line.deviceRate();
    }

    @Override
    public void close() {
        link.close();
    }
}
