package macs.ofai.bench.esgm;

import java.rmi.registry.Registry;
import java.rmi.server.UnicastRemoteObject;
import java.util.Map;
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

import macs.ofai.learning.esgm.BehaviourMonitoringModuleESGM;
import macs.ofai.learning.esgm.simulator.EsgmSimulator;
import macs.ofai.learning.modules.ApplicationSpacesModule;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.tools.ParameterProvider;

/**
 * Frames per second (score = frames/s) through the whole BehaviourMonitoringModuleESGM: pulled
 * over IIOP from the ESGM simulator serving {@link LiftingBenchSession} all at once, converted,
 * cut into the 40 TrajectorySets (pre and post 300 ms) and stored over RMI on loopback into a fresh
 * in-memory ApplicationSpacesModule each invocation, until all are acknowledged. Module creation
 * (its ORB) is outside the measured time; JacORB's raw rate is {@link EsgmPullBenchmark#rawPull}.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.Throughput)
@OutputTimeUnit(TimeUnit.SECONDS)
@Fork(1)
@Warmup(iterations = 2, time = 2)
@Measurement(iterations = 3, time = 3)
public class EsgmStoreBenchmark {

    static {
        // The module logs each stored set at info; in a benchmark that is only noise.
        System.setProperty("org.slf4j.simpleLogger.log.macs.ofai.learning.esgm", "warn");
    }

    private EsgmSimulator sim;
    private Registry registry;
    private int registryPort;
    private ApplicationSpacesModule asm;
    private BehaviourMonitoringModuleESGM module;

    @Setup(Level.Trial)
    public void start() throws Exception {
        System.setProperty("java.rmi.server.hostname", "127.0.0.1");
        sim = EsgmSimulator.start(LiftingBenchSession.SCRIPT, "127.0.0.1", 0, () -> Long.MAX_VALUE, 0, null, null);
        registryPort = EsgmSimulator.freePort("127.0.0.1");
        registry = RmiEndpoints.createRegistry(new RmiEndpoints.RegistryAddress("127.0.0.1", registryPort));
    }

    @TearDown(Level.Trial)
    public void stop() throws Exception {
        sim.close();
        UnicastRemoteObject.unexportObject(registry, true);
    }

    @Setup(Level.Invocation)
    public void freshModule() throws Exception {
        asm = new ApplicationSpacesModule(ParameterProvider.of(Map.of("ID", "bench"), "ApplicationSpacesModule"));
        registry.rebind("ApplicationSpacesModule", RmiEndpoints.export(asm, "127.0.0.1"));
        module = new BehaviourMonitoringModuleESGM(ParameterProvider.of(Map.of("ESGM", sim.corbaloc(),
                "ApplicationSpacesModuleInterface", "//127.0.0.1:" + registryPort + "/ApplicationSpacesModule",
                "PreApplicationLength", "300", "PostApplicationLength", "300", "PullInterval", "1",
                "StartMonitoring", "false"), "BehaviourMonitoringModule"));
    }

    @TearDown(Level.Invocation)
    public void stopModule() throws Exception {
        module.stopModule();
        UnicastRemoteObject.unexportObject(asm, true);
        asm.close();
    }

    @Benchmark
    @OperationsPerInvocation(LiftingBenchSession.FRAMES)
    public long pullConvertAndStore() throws Exception {
        module.startMonitoring();
        while (module.getNumberOfInvocations() < LiftingBenchSession.APPLICATIONS) {
            if (module.getLastError() != null) {
                throw new IllegalStateException(module.getLastError());
            }
            Thread.sleep(0, 200_000);
        }
        return module.getFramesPulled();
    }
}
