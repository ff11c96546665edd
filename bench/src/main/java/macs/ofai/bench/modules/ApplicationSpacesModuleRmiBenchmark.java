package macs.ofai.bench.modules;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.rmi.NotBoundException;
import java.rmi.Remote;
import java.rmi.RemoteException;
import java.rmi.registry.Registry;
import java.rmi.server.UnicastRemoteObject;
import java.util.HashMap;
import java.util.Map;
import java.util.Random;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;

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

import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.modules.ApplicationSpacesModule;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.tools.ParameterProvider;

/**
 * TrajectorySets per second into an ApplicationSpacesModule over loopback RMI (a registry and the
 * module exported on 127.0.0.1 in the benchmark JVM; the calls go through TCP as between
 * processes). {@code durable=true}: the module has a ModuleLocationWriter, so every add is written
 * and forced to disk before it returns; {@code false}: in memory only (the spec's default without
 * writer). A set holds {@code channels} Double channels of {@code samples} samples.
 *
 * <pre>
 * java -jar bench/target/benchmarks.jar ApplicationSpacesModuleRmiBenchmark -f 1 -t 8 -p durable=true
 * </pre>
 * (the defaults: 5 warm-up iterations of 4 s, 4 measured of 5 s; durable adds take about 20 s to
 * reach their steady rate)
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.Throughput)
@OutputTimeUnit(TimeUnit.SECONDS)
@Fork(value = 1, jvmArgsAppend = {"-Djava.rmi.server.hostname=127.0.0.1"})
// durable adds reach their steady rate after about 20 s (the JIT, the journal's first files)
@Warmup(iterations = 5, time = 4)
@Measurement(iterations = 4, time = 5)
public class ApplicationSpacesModuleRmiBenchmark {

    @Param({"true", "false"})
    public boolean durable;

    @Param({"4"})
    public int channels;

    @Param({"64"})
    public int samples;

    private Path dir;
    private Registry registry;
    private ApplicationSpacesModule module;
    private ApplicationSpacesModuleInterface stub;
    private TrajectorySet template;
    private final AtomicLong counter = new AtomicLong();

    @Setup(Level.Trial)
    public void start() throws IOException, NotBoundException {
        dir = Files.createTempDirectory("asm-bench");
        int port;
        try (var s = new java.net.ServerSocket(0, 1, java.net.InetAddress.getLoopbackAddress())) {
            port = s.getLocalPort();
        }
        RmiEndpoints.RegistryAddress address = new RmiEndpoints.RegistryAddress("127.0.0.1", port);
        registry = RmiEndpoints.createRegistry(address);
        Map<String, String> p = new HashMap<>();
        p.put("ID", "bench");
        if (durable) {
            p.put("ModuleLocationWriter", dir.resolve("bench").toString());
            p.put("MediatypeWriter", "filesystem");
            p.put("ApplicationSpacesModuleWriterPackage", "DEFAULT");
        }
        module = new ApplicationSpacesModule(ParameterProvider.of(p, "ApplicationSpacesModule"));
        Remote exported = RmiEndpoints.export(module, "127.0.0.1");
        registry.rebind("ApplicationSpacesModule", exported);
        stub = RmiEndpoints.ModuleURL.parse("//127.0.0.1:" + port + "/ApplicationSpacesModule")
                .lookup(ApplicationSpacesModuleInterface.class);
        template = set("template", channels, samples);
    }

    static TrajectorySet set(String id, int channels, int samples) {
        Random r = new Random(id.hashCode());
        TrajectorySet s = new TrajectorySet(id);
        long[] t = new long[samples];
        for (int i = 0; i < samples; i++) {
            t[i] = 100L * i;
        }
        for (int c = 0; c < channels; c++) {
            double[] v = new double[samples];
            for (int i = 0; i < samples; i++) {
                v[i] = r.nextGaussian();
            }
            s.add(GenericTrajectory.ofDoubles("channel " + c, t, v));
        }
        s.setBeginOfApplication(t[samples / 4]);
        s.setEndOfApplication(t[samples / 2]);
        return s;
    }

    /** A copy of the template under a fresh ID (made outside the timed call's server side). */
    private TrajectorySet next() {
        return copy(template, "s" + counter.incrementAndGet());
    }

    /** A copy of {@code template} under the ID {@code id}. */
    static TrajectorySet copy(TrajectorySet template, String id) {
        TrajectorySet s = new TrajectorySet(id);
        template.getTrajectories().forEach(t -> s.add(t.copy()));
        s.setBeginOfApplication(template.getBeginOfApplication());
        s.setEndOfApplication(template.getEndOfApplication());
        return s;
    }

    @Benchmark
    public void addTrajectorySet() throws RemoteException {
        stub.addTrajectorySet("bench space", next());
    }

    @TearDown(Level.Trial)
    public void stop() throws IOException {
        UnicastRemoteObject.unexportObject(module, true);
        UnicastRemoteObject.unexportObject(registry, true);
        module.close();
        removeLater(dir);
    }

    /**
     * Removes the benchmark's own temporary folder {@code dir} in a process of its own, not
     * waited for: tens of thousands of stored sets take many seconds to delete, and JMH's other
     * worker threads back off exponentially while one of them tears down.
     */
    static void removeLater(Path dir) throws IOException {
        new ProcessBuilder("rm", "-rf", "--", dir.toString())
                .redirectOutput(ProcessBuilder.Redirect.DISCARD)
                .redirectError(ProcessBuilder.Redirect.DISCARD)
                .start();
    }
}
