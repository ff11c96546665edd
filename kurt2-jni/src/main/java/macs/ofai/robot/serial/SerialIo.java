package macs.ofai.robot.serial;

/** Reading exact replies with deadlines, and pauses, shared by the serial drivers and simulators. */
final class SerialIo {
    private SerialIo() {
    }

    /**
     * Reads exactly {@code n} bytes within {@code timeoutMillis}.
     *
     * @throws SerialDeviceException naming {@code what} when nothing or only part of it came
     */
    static byte[] readExactly(SerialLink link, int n, int timeoutMillis, String what) throws SerialDeviceException {
        byte[] b = new byte[n];
        int got = 0;
        long deadline = System.nanoTime() + timeoutMillis * 1_000_000L;
        while (got < n) {
            int left = (int) ((deadline - System.nanoTime()) / 1_000_000);
            if (left <= 0) {
                break;
            }
            got += link.read(b, got, n - got, left);
        }
        if (got == 0) {
            throw new SerialDeviceException(String.format("%s on %s: no answer within %d ms at %d baud (wrong baud rate? device off?)",
                    what, link.name(), timeoutMillis, link.baudRate()));
        }
        if (got < n) {
            throw new SerialDeviceException(String.format("%s on %s: truncated reply, %d of %d bytes within %d ms",
                    what, link.name(), got, n, timeoutMillis));
        }
        return b;
    }

    /** Sleeps {@code ms}; an interrupt ends the sleep early and stays set. */
    static void sleep(long ms) {
        try {
            Thread.sleep(ms);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
