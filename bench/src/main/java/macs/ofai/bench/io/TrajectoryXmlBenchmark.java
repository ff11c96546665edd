package macs.ofai.bench.io;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;
import java.util.concurrent.TimeUnit;

import org.openjdk.jmh.annotations.AuxCounters;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;
import org.openjdk.jmh.annotations.Threads;
import org.openjdk.jmh.annotations.Warmup;

import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.io.trajectory.GenericTrajectoryXMLFileReader;
import macs.ofai.learning.io.trajectory.GenericTrajectoryXMLFileWriter;

/**
 * Reading and writing a Double trajectory as {@code trajectory.xml}, one thread. The counter
 * {@code megabytes} is the XML processed, so JMH reports MB/s (wall clock) directly for it; the
 * counters {@code totalMegabytes} / {@code cpuSeconds} give MB per CPU second (per core), printed
 * after each iteration, which holds on a machine whose cores are shared.
 *
 * <p>{@code values}: {@code sensor} — readings with three decimals (as sensors deliver them);
 * {@code random} — full-precision doubles (17 significant digits, the slow path of parsing).
 *
 * <p>Run: {@code java -jar bench/target/benchmarks.jar TrajectoryXmlBenchmark -f 1 -wi 2 -i 3}.
 */
@BenchmarkMode(Mode.Throughput)
@OutputTimeUnit(TimeUnit.SECONDS)
@Warmup(iterations = 2, time = 2)
@Measurement(iterations = 3, time = 2)
@Fork(1)
@Threads(1)
@State(Scope.Thread)
public class TrajectoryXmlBenchmark {
    @Param({"sensor", "random"})
    public String values;

    @Param({"100000"})
    public int samples;

    private final GenericTrajectoryXMLFileWriter writer = new GenericTrajectoryXMLFileWriter();
    private final GenericTrajectoryXMLFileReader reader = new GenericTrajectoryXMLFileReader();
    private GenericTrajectory<Double> trajectory;
    private byte[] xml;
    private Path dir;
    private Path file;

    /** Megabytes of XML processed, reported by JMH as a rate (MB/s of wall-clock time). */
    @State(Scope.Thread)
    @AuxCounters(AuxCounters.Type.OPERATIONS)
    public static class Bytes {
        public double megabytes;
    }

    /**
     * Totals per iteration: megabytes processed and the CPU seconds the benchmark thread spent on
     * them. Their ratio is MB/s per core, which — unlike the wall-clock rate — does not depend on
     * how many other processes share the machine's cores.
     */
    @State(Scope.Thread)
    @AuxCounters(AuxCounters.Type.EVENTS)
    public static class CpuTime {
        public double totalMegabytes;
        public double cpuSeconds;

        /** MB per CPU second so far (printed per iteration, for reading off). */
        double megabytesPerCpuSecond() {
            return cpuSeconds == 0 ? 0 : totalMegabytes / cpuSeconds;
        }

        @Setup(Level.Iteration)
        public void reset() {
            totalMegabytes = 0;
            cpuSeconds = 0;
        }

        @TearDown(Level.Iteration)
        public void print() {
            System.out.printf("%n[MB per CPU second of the benchmark thread: %.1f]%n", megabytesPerCpuSecond());
        }
    }

    private static final java.lang.management.ThreadMXBean THREADS = java.lang.management.ManagementFactory.getThreadMXBean();

    private static long cpu() {
        return THREADS.getCurrentThreadCpuTime();
    }

    /** Counts {@code megabytes} done since {@code cpuStart}: per second of wall time and per CPU second. */
    private static void account(Bytes b, CpuTime c, long cpuStart, double megabytes) {
        c.cpuSeconds += (cpu() - cpuStart) / 1e9;
        c.totalMegabytes += megabytes;
        b.megabytes += megabytes;
    }

    @Setup(Level.Trial)
    public void setUp() throws IOException {
        Random r = new Random(1);
        long[] t = new long[samples];
        double[] v = new double[samples];
        long time = 1_700_000_000_000L;
        for (int i = 0; i < samples; i++) {
            time += 10 + r.nextInt(5);
            t[i] = time;
            v[i] = values.equals("sensor") ? Math.round((200 + 50 * r.nextGaussian()) * 1000) / 1000.0 : r.nextGaussian() * 100;
        }
        trajectory = GenericTrajectory.ofDoubles("IR sensor 6", t, v);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        writer.write(trajectory, out, "memory");
        xml = out.toByteArray();
        dir = Files.createTempDirectory("trajectory-bench");
        file = dir.resolve("trajectory.xml");
        Files.write(file, xml);
    }

    @TearDown(Level.Trial)
    public void tearDown() throws IOException {
        Files.deleteIfExists(file);
        Files.deleteIfExists(dir.resolve("written.xml"));
        Files.deleteIfExists(dir);
    }

    @Benchmark
    public GenericTrajectory<?> readMemory(Bytes b, CpuTime c) throws IOException {
        long t0 = cpu();
        GenericTrajectory<?> t = reader.read(new ByteArrayInputStream(xml), "memory");
        account(b, c, t0, xml.length / 1e6);
        return t;
    }

    /** The streaming StAX reader alone, which every document not in the writer's form goes through. */
    @Benchmark
    public GenericTrajectory<?> readMemoryStreaming(Bytes b, CpuTime c) throws IOException {
        long t0 = cpu();
        GenericTrajectory<?> t = reader.readStreaming(new ByteArrayInputStream(xml), "memory");
        account(b, c, t0, xml.length / 1e6);
        return t;
    }

    @Benchmark
    public GenericTrajectory<?> readFile(Bytes b, CpuTime c) throws IOException {
        long t0 = cpu();
        GenericTrajectory<?> t = reader.readFile(file);
        account(b, c, t0, xml.length / 1e6);
        return t;
    }

    @Benchmark
    public long writeMemory(Bytes b, CpuTime c) throws IOException {
        long t0 = cpu();
        CountingSink sink = new CountingSink();
        writer.write(trajectory, sink, "memory");
        account(b, c, t0, sink.count / 1e6);
        return sink.count;
    }

    /** Atomic replacement of a file, forced to the device: what storing costs for real. */
    @Benchmark
    public void writeFileAtomically(Bytes b) throws IOException {
        writer.writeFile(trajectory, dir.resolve("written.xml"));
        b.megabytes += xml.length / 1e6;
    }

    /** An output that only counts. */
    static final class CountingSink extends OutputStream {
        long count;

        @Override
        public void write(int x) {
            count++;
        }

        @Override
        public void write(byte[] buf, int off, int len) {
            count += len;
        }
    }
}
