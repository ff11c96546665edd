package macs.ofai.bench.esgm;

import java.util.concurrent.TimeUnit;

import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OperationsPerInvocation;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;
import org.openjdk.jmh.annotations.Warmup;
import org.openjdk.jmh.infra.Blackhole;
import org.omg.CORBA.ORB;

import macs.ofai.esgm.PullResult;
import macs.ofai.esgm.StampedFrame;
import macs.ofai.learning.esgm.DataStructureConverter;
import macs.ofai.learning.esgm.EsgmConnection;
import macs.ofai.learning.esgm.EsgmOrbs;
import macs.ofai.learning.esgm.simulator.EsgmSimulator;
import macs.ofai.learning.esgm.simulator.SimulationScript;

/**
 * Frames per second (score = frames/s) pulled over IIOP on loopback from the ESGM simulator
 * serving {@link LiftingBenchSession} all at once: {@code rawPull} is JacORB alone (every stream
 * pulled in chunks of 1000 frames, the frames consumed, nothing else), {@code pullAndConvert} adds
 * {@link DataStructureConverter#toValue} of every frame. Compare with
 * {@link EsgmStoreBenchmark}, the whole BehaviourMonitoringModuleESGM, in the same run.
 *
 * <p>Run: {@code java -jar bench/target/benchmarks.jar 'Esgm.*Benchmark' -f 1 -wi 2 -i 3}.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.Throughput)
@OutputTimeUnit(TimeUnit.SECONDS)
@Fork(1)
@Warmup(iterations = 2, time = 2)
@Measurement(iterations = 3, time = 3)
public class EsgmPullBenchmark {

    private EsgmSimulator sim;
    private ORB orb;
    private EsgmConnection connection;
    private final DataStructureConverter converter = new DataStructureConverter();

    @Setup(Level.Trial)
    public void start() {
        sim = EsgmSimulator.start(LiftingBenchSession.SCRIPT, "127.0.0.1", 0, () -> Long.MAX_VALUE, 0, null, null);
        orb = EsgmOrbs.newClientOrb(5000, 10000);
        connection = EsgmConnection.atUrl(orb, sim.corbaloc());
    }

    @TearDown(Level.Trial)
    public void stop() {
        orb.shutdown(false);
        orb.destroy();
        sim.close();
    }

    @Benchmark
    @OperationsPerInvocation(LiftingBenchSession.FRAMES)
    public void rawPull(Blackhole bh) throws Exception {
        for (SimulationScript.Stream s : LiftingBenchSession.SCRIPT.streams()) {
            long from = 0;
            while (true) {
                PullResult r = connection.pull(s.name(), from, 1000);
                if (r.frames.length == 0) {
                    break;
                }
                for (StampedFrame f : r.frames) {
                    bh.consume(f.frame);
                }
                from = r.next;
            }
        }
    }

    @Benchmark
    @OperationsPerInvocation(LiftingBenchSession.FRAMES)
    public void pullAndConvert(Blackhole bh) throws Exception {
        for (SimulationScript.Stream s : LiftingBenchSession.SCRIPT.streams()) {
            long from = 0;
            while (true) {
                PullResult r = connection.pull(s.name(), from, 1000);
                if (r.frames.length == 0) {
                    break;
                }
                for (StampedFrame f : r.frames) {
                    bh.consume(converter.toValue(f.frame));
                }
                from = r.next;
            }
        }
    }
}
