package macs.ofai.bench.kurt2;

import java.util.concurrent.TimeUnit;

import macs.ofai.robot.serial.SickCrc;
import macs.ofai.robot.serial.SickException;
import macs.ofai.robot.serial.SickLms200;
import macs.ofai.robot.serial.SickScan;
import macs.ofai.robot.serial.SickTelegram;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;

/**
 * SICK LMS 200 on the host: CRC-16 over a full 401-value telegram (811 bytes), and decoding of a
 * measured-values telegram into a scan; operations per second (telegrams).
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.Throughput)
@OutputTimeUnit(TimeUnit.SECONDS)
public class SickBenchmark {
    private byte[] wire;
    private SickTelegram telegram;

    @Setup(Level.Trial)
    public void setUp() {
        int count = 401;
        byte[] d = new byte[2 + 2 * count + 1];
        d[0] = (byte) count;
        d[1] = (byte) (count >> 8);
        for (int i = 0; i < count; i++) {
            int r = 200 + (i * 37) % 700;
            d[2 + 2 * i] = (byte) r;
            d[3 + 2 * i] = (byte) (r >> 8);
        }
        d[d.length - 1] = 0x10;
        telegram = new SickTelegram(0x80, 0xB0, d);
        wire = telegram.encode();
    }

    /** Telegrams (811 bytes before the CRC) checked per second. */
    @Benchmark
    public int crc() {
        return SickCrc.crc(wire, 0, wire.length - 2);
    }

    /** 401-value scans decoded per second. */
    @Benchmark
    public SickScan decodeScan() throws SickException {
        return SickLms200.decodeMeasuredValues(telegram, 100, 25, "bench");
    }
}
