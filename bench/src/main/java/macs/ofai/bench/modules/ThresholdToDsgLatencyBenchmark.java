package macs.ofai.bench.modules;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.rmi.NotBoundException;
import java.rmi.Remote;
import java.rmi.RemoteException;
import java.rmi.registry.Registry;
import java.rmi.server.UnicastRemoteObject;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;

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
import org.openjdk.jmh.annotations.Warmup;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.modules.ApplicationSpacesModule;
import macs.ofai.learning.modules.PartitioningModule;
import macs.ofai.learning.modules.learningcontrol.PartitioningControlModuleCounterBased;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.tools.ParameterProvider;

/**
 * End-to-end latency from the Threshold-th add to the DSGs being available: an
 * ApplicationSpacesModule (durable, with a writer), a PartitioningModule (GraphPartitioner, POST)
 * and a PartitioningControlModuleCounterBased (Threshold 4, UpdateInterval {@code interval}
 * seconds) exported over loopback RMI; each invocation adds the demo's four TrajectorySets to a
 * fresh space and measures from the return of the fourth add until the space's GraphPartitioner
 * can be read back (polled every millisecond). The latency is at most one UpdateInterval of
 * waiting plus the partitioning and the two RMI round trips.
 *
 * <pre>
 * java -jar bench/target/benchmarks.jar ThresholdToDsgLatencyBenchmark -f 1 -wi 2 -i 5
 * </pre>
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.SingleShotTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Fork(value = 1, jvmArgsAppend = {"-Djava.rmi.server.hostname=127.0.0.1", "--add-modules", "jdk.incubator.vector"})
@Warmup(iterations = 3)
@Measurement(iterations = 10)
public class ThresholdToDsgLatencyBenchmark {

    @Param({"0.05", "1"})
    public double interval;

    private Path dir;
    private Registry registry;
    private ApplicationSpacesModule asm;
    private PartitioningModule pm;
    private PartitioningControlModuleCounterBased pcm;
    private ApplicationSpacesModuleInterface stub;
    private List<TrajectorySet> sets;
    private final AtomicInteger round = new AtomicInteger();

    @Setup(Level.Trial)
    public void start() throws IOException, NotBoundException {
        dir = Files.createTempDirectory("latency-bench");
        int port;
        try (var s = new java.net.ServerSocket(0, 1, java.net.InetAddress.getLoopbackAddress())) {
            port = s.getLocalPort();
        }
        String host = "127.0.0.1:" + port;
        registry = RmiEndpoints.createRegistry(new RmiEndpoints.RegistryAddress("127.0.0.1", port));
        asm = new ApplicationSpacesModule(ParameterProvider.of(Map.of("ID", "bench",
                "ModuleLocationWriter", dir.resolve("bench").toString(), "MediatypeWriter", "filesystem",
                "ApplicationSpacesModuleWriterPackage", "DEFAULT"), "ApplicationSpacesModule"));
        pm = new PartitioningModule(ParameterProvider.of(Map.of("Part", "POST",
                "Partitioner", "macs.ofai.learning.partitioning.GraphPartitioner"), "GraphPartitioner"));
        bind("ApplicationSpacesModule", asm);
        bind("GraphPartitioner", pm);
        pcm = new PartitioningControlModuleCounterBased(ParameterProvider.of(Map.of("Threshold", "4",
                "UpdateInterval", Double.toString(interval),
                "ApplicationSpacesModuleInterface", "//" + host + "/ApplicationSpacesModule",
                "PartitioningModuleInterface", "//" + host + "/GraphPartitioner"), "PartitioningControlModule"));
        stub = RmiEndpoints.ModuleURL.parse("//" + host + "/ApplicationSpacesModule")
                .lookup(ApplicationSpacesModuleInterface.class);
        ApplicationSpace demo = macs.ofai.learning.demo.DemoData.actionA();
        sets = demo.getTrajectorySetList();
    }

    private void bind(String id, Remote module) throws RemoteException {
        registry.rebind(id, RmiEndpoints.export(module, "127.0.0.1"));
    }

    @Benchmark
    public Object thresholdToDsgs() throws RemoteException, InterruptedException {
        String space = "Action A " + round.incrementAndGet();
        for (int i = 0; i < 3; i++) {
            stub.addTrajectorySet(space, sets.get(i));
        }
        long start = System.nanoTime();
        stub.addTrajectorySet(space, sets.get(3));
        Object p;
        while ((p = stub.getPartitioner(space, "GraphPartitioner")) == null) {
            Thread.sleep(1);
            if (System.nanoTime() - start > 60_000_000_000L) {
                throw new IllegalStateException("no partitioning within 60 s: " + pcm.getLastError());
            }
        }
        return p;
    }

    @TearDown(Level.Trial)
    public void stop() throws IOException {
        pcm.close();
        UnicastRemoteObject.unexportObject(asm, true);
        UnicastRemoteObject.unexportObject(pm, true);
        UnicastRemoteObject.unexportObject(registry, true);
        asm.close();
        try (var w = Files.walk(dir)) {
            w.sorted(java.util.Comparator.reverseOrder()).forEach(f -> f.toFile().delete());
        }
    }
}
