package macs.ofai.robot.kurt2.guest;

import java.util.Locale;

import macs.ofai.robot.kurt2.CanBus;
import macs.ofai.robot.kurt2.CanFrame;
import macs.ofai.robot.kurt2.SocketCanBus;

/**
 * The Java side of the SocketCAN throughput benchmark (src/test/c/canbench.c is the C side, the
 * same loop): N frames written through the JNI shim on one raw socket bound to IFACE and read back
 * on a second, one at a time. Warms up with N/5 frames first. Prints "java frames/s RATE".
 * Run in the qemu guest by ci/guest-bench.sh.
 */
public final class SocketCanThroughput {
    private SocketCanThroughput() {
    }

    public static void main(String[] args) throws Exception {
        String iface = args.length > 0 ? args[0] : "vcan0";
        int n = args.length > 1 ? Integer.parseInt(args[1]) : 100_000;
        try (CanBus tx = SocketCanBus.open(iface); CanBus rx = SocketCanBus.open(iface)) {
            loop(tx, rx, n / 5);
            long t0 = System.nanoTime();
            loop(tx, rx, n);
            double s = (System.nanoTime() - t0) / 1e9;
            System.out.println(String.format(Locale.ROOT, "java frames/s %.0f", n / s));
        }
    }

    private static void loop(CanBus tx, CanBus rx, int n) throws Exception {
        byte[] d = new byte[8];
        for (int i = 0; i < n; i++) {
            d[0] = (byte) i;
            tx.send(CanFrame.of(0x009, d));
            CanFrame f = rx.receive(1000);
            if (f == null || f.data()[0] != (byte) i) {
                throw new IllegalStateException("frame " + i + " lost or out of order: " + f);
            }
        }
    }
}
