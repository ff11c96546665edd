package macs.ofai.learning.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.omg.CORBA.ORB;

import macs.ofai.esgm.PullResult;
import macs.ofai.esgm.StreamInfo;
import macs.ofai.esgm.UnknownStream;
import macs.ofai.learning.esgm.simulator.LiftingSession;
import macs.ofai.learning.esgm.simulator.SimulationScript;
import macs.ofai.tools.ParameterProvider;

/**
 * Interoperability with an ORB this project did not write: the C++ omniORB ESGM, compiled from
 * the same idl/ (standardised: omniidl refuses spec 4.1's forward-declared struct), serves a
 * scripted session in another process, and the JacORB bridge pulls it exactly, EntityFrames of
 * AttributeValuePairs included, and records it.
 */
class OmniOrbInteropTest {

    @Test
    @Timeout(300)
    void jacorbPullsExactlyWhatTheOmniOrbPeerServes() throws Exception {
        SimulationScript script = new LiftingSession().seed(8).script(true, false, true);
        try (OmniOrbPeer peer = new OmniOrbPeer(script)) {
            ORB orb = EsgmOrbs.newClientOrb(2000, 5000);
            try {
                EsgmConnection c = EsgmConnection.atUrl(orb, peer.corbaloc());
                StreamInfo[] streams = c.listStreams();
                assertEquals(script.streams().size(), streams.length);
                for (int i = 0; i < streams.length; i++) {
                    SimulationScript.Stream s = script.streams().get(i);
                    assertEquals(s.name(), streams[i].name);
                    assertEquals(s.entity(), streams[i].entity);
                    PullResult r = c.pull(s.name(), 0, 0);
                    assertEquals(s.frames().size(), r.frames.length);
                    assertEquals(s.frames().size(), r.next);
                    for (int k = 0; k < r.frames.length; k++) {
                        assertEquals(k, r.frames[k].position);
                        IiopPullTest.assertSameFrame(s.frames().get(k), r.frames[k]);
                    }
                    assertEquals(List.of(), List.of(c.pull(s.name(), r.next, 0).frames));
                }
                assertEquals(Long.MAX_VALUE, c.currentTime());
                UnknownStream e = assertThrows(UnknownStream.class, () -> c.pull("sonar 9", 0, 1));
                assertEquals("sonar 9", e.name);
            } finally {
                orb.shutdown(false);
                orb.destroy();
            }
        }
    }

    @Test
    @Timeout(300)
    void theMonitoringModuleRecordsASessionServedByOmniOrb(@TempDir Path dir) throws Exception {
        SimulationScript script = new LiftingSession().seed(9).script(MonitoringPipelineTest.OUTCOMES);
        try (OmniOrbPeer peer = new OmniOrbPeer(script); RmiFixture rmi = new RmiFixture(dir.resolve("asm"))) {
            BehaviourMonitoringModuleESGM m = new BehaviourMonitoringModuleESGM(ParameterProvider.of(
                    MonitoringPipelineTest.parameters(peer.corbaloc(), rmi.url()), "BehaviourMonitoringModule"));
            try {
                MonitoringPipelineTest.awaitStored(m, MonitoringPipelineTest.OUTCOMES.length, 60_000);
                assertEquals(List.of(), m.getWarnings());
            } finally {
                m.stopModule();
            }
            assertTrue(peer.isAlive());
            SessionAssertions.assertRecorded(script, rmi.space(LiftingSession.BEHAVIOUR),
                    MonitoringPipelineTest.PRE, MonitoringPipelineTest.POST);
            SessionAssertions.assertPartitionsRecoverOutcomes(script, rmi.space(LiftingSession.BEHAVIOUR));
        }
    }
}
