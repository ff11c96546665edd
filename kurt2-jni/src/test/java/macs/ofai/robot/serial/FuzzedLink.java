package macs.ofai.robot.serial;

/**
 * A serial link whose device answers with given bytes, then with silence (a read returns 0 at
 * once instead of waiting), and ignores what is written: for fuzzing the drivers' reply decoding.
 */
final class FuzzedLink implements SerialLink {
    private final byte[] replies;
    private int next;

    FuzzedLink(byte[] replies) {
        this.replies = replies;
    }

    @Override
    public String name() {
        return "fuzz";
    }

    @Override
    public void write(byte[] data) {
    }

    @Override
    public int read(byte[] buf, int off, int max, int timeoutMillis) {
        int n = Math.min(max, replies.length - next);
        System.arraycopy(replies, next, buf, off, n);
        next += n;
        return n;
    }

    @Override
    public void discardInput() {
    }

    @Override
    public void setBaudRate(int baud) {
    }

    @Override
    public int baudRate() {
        return 9600;
    }

    @Override
    public void close() {
    }
}
