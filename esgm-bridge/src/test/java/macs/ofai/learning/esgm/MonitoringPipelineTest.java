package macs.ofai.learning.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.esgm.simulator.EsgmSimulator;
import macs.ofai.learning.esgm.simulator.LiftingSession;
import macs.ofai.learning.esgm.simulator.SimulationScript;
import macs.ofai.tools.ParameterProvider;

/**
 * The whole pipeline in one JVM but over the real wire: the simulator's ORB serves a scripted
 * session in real time over IIOP on loopback, the bridge's own ORB pulls it, and the TrajectorySets
 * go over real RMI into an ApplicationSpacesModule; partitioning them recovers the outcomes.
 */
class MonitoringPipelineTest {

    static final boolean[] OUTCOMES = {true, false, true, true, false, false, true, false};
    static final long PRE = 200;
    static final long POST = 300;

    static Map<String, String> parameters(String esgm, String asm) {
        Map<String, String> m = new HashMap<>();
        m.put("ESGM", esgm);
        m.put("ApplicationSpacesModuleInterface", asm);
        m.put("PreApplicationLength", Long.toString(PRE));
        m.put("PostApplicationLength", Long.toString(POST));
        m.put("PullInterval", "20");
        m.put("StartAt", "OLDEST");
        m.put("ReplyTimeout", "1000");
        m.put("ConnectTimeout", "1000");
        m.put("MaximumReconnectDelay", "400");
        return m;
    }

    static void awaitStored(BehaviourMonitoringModuleESGM m, int n, long millis) throws InterruptedException {
        long deadline = System.currentTimeMillis() + millis;
        while (m.getNumberOfInvocations() < n && System.currentTimeMillis() < deadline) {
            Thread.sleep(50);
        }
        assertEquals(n, m.getNumberOfInvocations(), "TrajectorySets stored; warnings: " + m.getWarnings());
    }

    @Test
    @Timeout(120)
    void scriptedSessionArrivesAsTrajectorySetsAndPartitionsByOutcome(@TempDir Path dir) throws Exception {
        SimulationScript script = new LiftingSession().seed(11).script(OUTCOMES);
        try (RmiFixture rmi = new RmiFixture(dir.resolve("asm"));
                EsgmSimulator sim = EsgmSimulator.start(script, "127.0.0.1", 0,
                        EsgmSimulator.clock(script.firstStamp(), 4.0), 0, null, null)) {
            BehaviourMonitoringModuleESGM m = new BehaviourMonitoringModuleESGM(
                    ParameterProvider.of(parameters(sim.corbaloc(), rmi.url()), "BehaviourMonitoringModule"));
            try {
                awaitStored(m, OUTCOMES.length, 60_000);
                assertEquals(List.of(), m.getWarnings());
                assertEquals(0, m.getFramesRejected());
            } finally {
                m.stopModule();
            }
            SessionAssertions.assertRecorded(script, rmi.space(LiftingSession.BEHAVIOUR), PRE, POST);
            SessionAssertions.assertPartitionsRecoverOutcomes(script, rmi.space(LiftingSession.BEHAVIOUR));
            assertEquals(java.util.Set.of(LiftingSession.BEHAVIOUR), rmi.asm.getApplicationSpaceIDs());
            // Acknowledged = persisted: what the module wrote reads back the same.
            SessionAssertions.assertRecorded(script, rmi.persistedSpace(LiftingSession.BEHAVIOUR), PRE, POST);
        }
    }

    @Test
    @Timeout(60)
    void onlyTheConfiguredStreamsAreRecordedAndAMissingOneIsNamed(@TempDir Path dir) throws Exception {
        SimulationScript script = new LiftingSession().seed(12).script(true, false);
        try (RmiFixture rmi = new RmiFixture(dir.resolve("asm"));
                EsgmSimulator sim = EsgmSimulator.start(script, "127.0.0.1", 0, () -> Long.MAX_VALUE, 0, null, null)) {
            Map<String, String> p = parameters(sim.corbaloc(), rmi.url());
            p.put("Streams", "gripper height, object class, sonar 9");
            BehaviourMonitoringModuleESGM m = new BehaviourMonitoringModuleESGM(
                    ParameterProvider.of(p, "BehaviourMonitoringModule"));
            try {
                awaitStored(m, 2, 30_000);
            } finally {
                m.stopModule();
            }
            assertEquals(1, m.getWarnings().size(), m.getWarnings().toString());
            String w = m.getWarnings().get(0);
            assertTrue(w.contains("stream 'sonar 9' is not offered by ESGM " + sim.corbaloc()), w);
            for (var set : rmi.space(LiftingSession.BEHAVIOUR).getTrajectorySets()) {
                assertEquals(java.util.Set.of(LiftingSession.BEHAVIOUR_STATE, "gripper height", "object class"),
                        set.getTrajectoryIDs());
            }
        }
    }
}
