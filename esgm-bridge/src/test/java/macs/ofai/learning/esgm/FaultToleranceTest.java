package macs.ofai.learning.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Collections;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.function.LongSupplier;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.omg.CORBA.ORB;

import macs.ofai.esgm.AttributeValuePair;
import macs.ofai.esgm.EntityFrame;
import macs.ofai.learning.esgm.simulator.EsgmSimulator;
import macs.ofai.learning.esgm.simulator.LiftingSession;
import macs.ofai.learning.esgm.simulator.SimulationScript;
import macs.ofai.tools.ParameterProvider;

/**
 * Bad input and bad servers: bad frames are skipped with a warning naming stream, position and
 * frame; an ESGM that goes away and comes back, and an ApplicationSpacesModule that refuses for a
 * while, cost nothing; a server that accepts connections and never answers makes calls time out,
 * and nothing hangs.
 */
class FaultToleranceTest {

    private static final boolean[] OUTCOMES = {true, false, true, false};

    private static AttributeValuePair pair(String a, Object v) {
        return new AttributeValuePair(a, DataStructureConverter.basic(v));
    }

    /** The script with bad frames inserted after frame {@code at} of some streams. */
    private static SimulationScript withBadFrames(SimulationScript s, Set<EntityFrame> bad, int at) {
        Map<String, EntityFrame> inject = Map.of(
                "gripper force", new EntityFrame("Double", new AttributeValuePair[0]),
                "object blob", new EntityFrame("ColorBlob", new AttributeValuePair[] {pair("x", 1.0), pair("y", 1.0),
                        pair("size", 1.0), pair("red", 1.5), pair("green", 1), pair("blue", 1)}),
                "contact", new EntityFrame("Switch", new AttributeValuePair[] {pair("closed", true)}),
                "object class", new EntityFrame("Double", new AttributeValuePair[] {pair("value", 2.0)}),
                "gripper height", new EntityFrame("Double", new AttributeValuePair[] {pair("value", 9.0)}));
        List<SimulationScript.Stream> streams = new ArrayList<>();
        for (SimulationScript.Stream st : s.streams()) {
            List<SimulationScript.Frame> frames = new ArrayList<>(st.frames());
            EntityFrame b = inject.get(st.name());
            if (b != null) {
                SimulationScript.Frame prev = frames.get(at);
                // Stamped like the frame before (in time) for most; 30 ms back for the out-of-order one.
                long stamp = st.name().equals("gripper height") ? prev.stamp() - 30 : prev.stamp() + 1;
                frames.add(at + 1, new SimulationScript.Frame(stamp, b));
                bad.add(b);
            }
            streams.add(new SimulationScript.Stream(st.name(), st.entity(), frames));
        }
        return new SimulationScript(streams, s.applications());
    }

    private static boolean anyWarning(BehaviourMonitoringModuleESGM m, String... parts) {
        for (String w : m.getWarnings()) {
            boolean all = true;
            for (String p : parts) {
                all &= w.contains(p);
            }
            if (all) {
                return true;
            }
        }
        return false;
    }

    @Test
    @Timeout(120)
    void badFramesAreSkippedWithWarningsNamingThemAndTheRestIsRecorded(@TempDir Path dir) throws Exception {
        Set<EntityFrame> bad = Collections.newSetFromMap(new IdentityHashMap<>());
        SimulationScript base = new LiftingSession().seed(2).script(OUTCOMES);
        // Frame 80 lies inside the second application's window (begin 2800 - pre 200 .. end + 300).
        SimulationScript script = withBadFrames(base, bad, 85);
        try (RmiFixture rmi = new RmiFixture(dir.resolve("asm"));
                EsgmSimulator sim = EsgmSimulator.start(script, "127.0.0.1", 0, () -> Long.MAX_VALUE, 0, null, null)) {
            BehaviourMonitoringModuleESGM m = new BehaviourMonitoringModuleESGM(ParameterProvider.of(
                    MonitoringPipelineTest.parameters(sim.corbaloc(), rmi.url()), "BehaviourMonitoringModule"));
            try {
                MonitoringPipelineTest.awaitStored(m, OUTCOMES.length, 60_000);
            } finally {
                m.stopModule();
            }
            assertEquals(5, m.getFramesRejected(), m.getWarnings().toString());
            assertTrue(anyWarning(m, "stream 'gripper force' position 86", "frame 'Double'", "'value'", "missing"),
                    m.getWarnings().toString());
            assertTrue(anyWarning(m, "stream 'object blob' position 86", "'red'", "is a double, expected a long"),
                    m.getWarnings().toString());
            assertTrue(anyWarning(m, "stream 'contact' position 86", "frame 'Switch'", "unknown entity name"),
                    m.getWarnings().toString());
            assertTrue(anyWarning(m, "stream 'object class' position 86", "frame 'Double' in a stream of Index"),
                    m.getWarnings().toString());
            assertTrue(anyWarning(m, "stream 'gripper height' position 86", "falls behind", "out of order"),
                    m.getWarnings().toString());
            assertEquals(5, m.getWarnings().size(), m.getWarnings().toString());
            SessionAssertions.assertRecorded(script, rmi.space(LiftingSession.BEHAVIOUR),
                    MonitoringPipelineTest.PRE, MonitoringPipelineTest.POST, bad);
        }
    }

    @Test
    @Timeout(120)
    void esgmAndApplicationSpacesModuleThatDisappearAndComeBackLoseNothing(@TempDir Path dir) throws Exception {
        SimulationScript script = new LiftingSession().seed(4).script(OUTCOMES);
        int port = EsgmSimulator.freePort("127.0.0.1");
        // One script clock across both lives of the server: the robot goes on while the ESGM is away.
        LongSupplier clock = EsgmSimulator.clock(script.firstStamp(), 2.0);
        try (RmiFixture rmi = new RmiFixture(dir.resolve("asm"))) {
            EsgmSimulator sim = EsgmSimulator.start(script, "127.0.0.1", port, clock, 0, null, null);
            BehaviourMonitoringModuleESGM m = new BehaviourMonitoringModuleESGM(ParameterProvider.of(
                    MonitoringPipelineTest.parameters(sim.corbaloc(), rmi.url()), "BehaviourMonitoringModule"));
            try {
                MonitoringPipelineTest.awaitStored(m, 1, 60_000);
                rmi.takeDown();
                sim.close(); // mid-stream: the second application is under way or about to begin
                long down = System.currentTimeMillis();
                while (!anyWarning(m, "ESGM corbaloc::127.0.0.1:" + port + "/ESGM")
                        && System.currentTimeMillis() - down < 10_000) {
                    Thread.sleep(20);
                }
                Thread.sleep(1500);
                sim = EsgmSimulator.start(script, "127.0.0.1", port, clock, 0, null, null);
                Thread.sleep(2000);
                rmi.bringUp();
                MonitoringPipelineTest.awaitStored(m, OUTCOMES.length, 60_000);
            } finally {
                m.stopModule();
                sim.close();
            }
            assertTrue(anyWarning(m, "ESGM corbaloc::127.0.0.1:" + port + "/ESGM", "retrying in"),
                    m.getWarnings().toString());
            assertTrue(anyWarning(m, "could not be stored into " + rmi.url(), "retrying in"), m.getWarnings().toString());
            assertEquals(0, m.getFramesRejected());
            SessionAssertions.assertRecorded(script, rmi.space(LiftingSession.BEHAVIOUR),
                    MonitoringPipelineTest.PRE, MonitoringPipelineTest.POST);
        }
    }

    @Test
    @Timeout(120)
    void applicationSpacesModuleThatNeverAcknowledgesIsRetriedAfterStoreTimeout(@TempDir Path dir) throws Exception {
        SimulationScript script = new LiftingSession().seed(5).script(OUTCOMES);
        java.util.concurrent.CountDownLatch release = new java.util.concurrent.CountDownLatch(1);
        java.util.concurrent.atomic.AtomicInteger adds = new java.util.concurrent.atomic.AtomicInteger();
        try (RmiFixture rmi = new RmiFixture(dir.resolve("asm"));
                EsgmSimulator sim = EsgmSimulator.start(script, "127.0.0.1", 0, () -> Long.MAX_VALUE, 0, null, null)) {
            // the real module behind a front whose first add never answers (until the test ends)
            macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface real = rmi.asm;
            var front = (macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface) java.lang.reflect.Proxy
                    .newProxyInstance(getClass().getClassLoader(),
                            new Class<?>[] {macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface.class},
                            (proxy, method, args) -> {
                                if (method.getName().equals("addTrajectorySet") && adds.incrementAndGet() == 1) {
                                    release.await();
                                }
                                try {
                                    return method.invoke(real, args);
                                } catch (java.lang.reflect.InvocationTargetException e) {
                                    throw e.getCause();
                                }
                            });
            java.rmi.Remote stub = java.rmi.server.UnicastRemoteObject.exportObject(front, 0);
            rmi.registry.rebind("Hanging", stub);
            Map<String, String> parameters = new java.util.HashMap<>(MonitoringPipelineTest.parameters(sim.corbaloc(),
                    "//127.0.0.1:" + rmi.port + "/Hanging"));
            parameters.put("StoreTimeout", "500");
            BehaviourMonitoringModuleESGM m = new BehaviourMonitoringModuleESGM(ParameterProvider.of(parameters,
                    "BehaviourMonitoringModule"));
            try {
                MonitoringPipelineTest.awaitStored(m, OUTCOMES.length, 60_000);
            } finally {
                long t0 = System.nanoTime();
                m.stopModule();
                assertTrue(System.nanoTime() - t0 < 15_000_000_000L, "stopModule took too long");
                release.countDown();
                java.rmi.server.UnicastRemoteObject.unexportObject(front, true);
            }
            assertTrue(anyWarning(m, "no acknowledgement within 500 ms (StoreTimeout)", "retrying in"),
                    m.getWarnings().toString());
            assertTrue(adds.get() > OUTCOMES.length, "the timed-out store was made again: " + adds.get());
            SessionAssertions.assertRecorded(script, rmi.space(LiftingSession.BEHAVIOUR),
                    MonitoringPipelineTest.PRE, MonitoringPipelineTest.POST);
        }
    }

    @Test
    @Timeout(60)
    void framesTheEsgmNoLongerHoldsAreNamedAsLost(@TempDir Path dir) throws Exception {
        SimulationScript script = new LiftingSession().seed(3).script(OUTCOMES);
        int n = script.stream("contact").frames().size();
        try (RmiFixture rmi = new RmiFixture(dir.resolve("asm"));
                EsgmSimulator sim = EsgmSimulator.start(script, "127.0.0.1", 0, () -> Long.MAX_VALUE, 50, null, null)) {
            BehaviourMonitoringModuleESGM m = new BehaviourMonitoringModuleESGM(ParameterProvider.of(
                    MonitoringPipelineTest.parameters(sim.corbaloc(), rmi.url()), "BehaviourMonitoringModule"));
            try {
                long t0 = System.currentTimeMillis();
                while (m.getWarnings().size() < script.streams().size() && System.currentTimeMillis() - t0 < 20_000) {
                    Thread.sleep(20);
                }
            } finally {
                m.stopModule();
            }
            for (SimulationScript.Stream s : script.streams()) {
                assertTrue(anyWarning(m, "stream '" + s.name() + "': positions 0.." + (n - 51),
                        "no longer held by ESGM " + sim.corbaloc()), m.getWarnings().toString());
            }
        }
    }

    /** Accepts connections and never answers. */
    private static final class SilentServer implements AutoCloseable {
        final ServerSocket ss;
        final List<Socket> held = Collections.synchronizedList(new ArrayList<>());
        final Thread t;

        SilentServer() throws IOException {
            ss = new ServerSocket(0, 50, InetAddress.getByName("127.0.0.1"));
            t = new Thread(() -> {
                try {
                    while (true) {
                        held.add(ss.accept());
                    }
                } catch (IOException closed) {
                    // done
                }
            }, "silent server");
            t.setDaemon(true);
            t.start();
        }

        String url() {
            return "corbaloc::127.0.0.1:" + ss.getLocalPort() + "/ESGM";
        }

        @Override
        public void close() throws IOException {
            ss.close();
            for (Socket s : held) {
                s.close();
            }
        }
    }

    @Test
    @Timeout(60)
    void serverThatNeverAnswersTimesOutAndNothingHangs() throws Exception {
        try (SilentServer silent = new SilentServer()) {
            ORB orb = EsgmOrbs.newClientOrb(1000, 700);
            try {
                EsgmConnection c = EsgmConnection.atUrl(orb, silent.url());
                EsgmUnavailableException e = assertTimeoutPreemptively(Duration.ofSeconds(5),
                        () -> assertThrows(EsgmUnavailableException.class, () -> c.pull("contact", 0, 10)));
                assertTrue(e.getMessage().contains(silent.url()) && e.getMessage().contains("TIMEOUT")
                        && e.getMessage().contains("'contact'"), e.getMessage());
            } finally {
                orb.shutdown(false);
                orb.destroy();
            }
            Map<String, String> p = MonitoringPipelineTest.parameters(silent.url(), "//127.0.0.1:1/ApplicationSpacesModule");
            p.put("ReplyTimeout", "500");
            BehaviourMonitoringModuleESGM m = new BehaviourMonitoringModuleESGM(
                    ParameterProvider.of(p, "BehaviourMonitoringModule"));
            long t0 = System.currentTimeMillis();
            while (!anyWarning(m, silent.url(), "no reply in time (TIMEOUT)") && System.currentTimeMillis() - t0 < 10_000) {
                Thread.sleep(20);
            }
            assertTrue(anyWarning(m, silent.url(), "no reply in time (TIMEOUT)", "retrying in"), m.getWarnings().toString());
            assertTimeoutPreemptively(Duration.ofSeconds(5), m::stopModule);
            assertTrue(!m.isRunning());
        }
    }

    @Test
    void unknownAndMalformedParametersAreNamed() {
        var e = assertThrows(macs.ofai.tools.ParameterException.class, () -> new BehaviourMonitoringModuleESGM(
                ParameterProvider.of(Map.of("PullIntervall", "20"), "BehaviourMonitoringModule")));
        assertTrue(e.getMessage().contains("PullIntervall") && e.getMessage().contains("unknown"), e.getMessage());
        e = assertThrows(macs.ofai.tools.ParameterException.class, () -> new BehaviourMonitoringModuleESGM(
                ParameterProvider.of(Map.of("ESGM", "http://127.0.0.1/esgm"), "BehaviourMonitoringModule")));
        assertTrue(e.getMessage().contains("ESGM") && e.getMessage().contains("corbaloc"), e.getMessage());
        e = assertThrows(macs.ofai.tools.ParameterException.class, () -> new BehaviourMonitoringModuleESGM(
                ParameterProvider.of(Map.of("ESGM", "corbaloc::127.0.0.1:1/ESGM", "NamingService",
                        "corbaloc::127.0.0.1:2/NameService"), "BehaviourMonitoringModule")));
        assertTrue(e.getMessage().contains("NamingService") && e.getMessage().contains("not both"), e.getMessage());
        e = assertThrows(macs.ofai.tools.ParameterException.class, () -> new BehaviourMonitoringModuleESGM(
                ParameterProvider.of(Map.of("PreApplicationLength", "-5"), "BehaviourMonitoringModule")));
        assertTrue(e.getMessage().contains("PreApplicationLength"), e.getMessage());
    }
}
