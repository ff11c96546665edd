package macs.ofai.learning.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.omg.CORBA.ORB;

import macs.ofai.learning.esgm.simulator.EsgmSimulator;
import macs.ofai.learning.esgm.simulator.LiftingSession;
import macs.ofai.learning.esgm.simulator.SimulationScript;
import macs.ofai.tools.ParameterProvider;

/**
 * Finding the ESGM through a naming service (JacORB's NameServer, in a process of its own): by
 * the module's NamingService/ESGMName parameters and by a corbaname URL.
 */
class NamingServiceTest {

    @TempDir
    static Path dir;
    static JavaProcess nameServer;
    static String naming;
    static SimulationScript script;
    static EsgmSimulator sim;

    @BeforeAll
    static void start() throws Exception {
        int port = EsgmSimulator.freePort("127.0.0.1");
        nameServer = new JavaProcess("NameServer", dir, List.of("-DOAIAddr=127.0.0.1", "-DOAPort=" + port,
                "-Djacorb.naming.db_dir=" + dir, "-Dorg.omg.CORBA.ORBClass=org.jacorb.orb.ORB",
                "-Dorg.omg.CORBA.ORBSingletonClass=org.jacorb.orb.ORBSingleton"), "org.jacorb.naming.NameServer");
        naming = "corbaloc::127.0.0.1:" + port + "/NameService";
        script = new LiftingSession().seed(6).script(true, false);
        long deadline = System.currentTimeMillis() + 30_000;
        while (true) {
            try {
                sim = EsgmSimulator.start(script, "127.0.0.1", 0, () -> Long.MAX_VALUE, 0, naming, "ESGM");
                return;
            } catch (IllegalStateException e) {
                if (System.currentTimeMillis() > deadline || !nameServer.isAlive()) {
                    throw new IllegalStateException("no naming service: " + e + "\n" + nameServer.output(), e);
                }
                Thread.sleep(200);
            }
        }
    }

    @AfterAll
    static void stop() throws Exception {
        if (sim != null) {
            sim.close();
        }
        nameServer.close();
    }

    @Test
    void connectionsByNameAndByCorbanameUrlPull() throws Exception {
        ORB orb = EsgmOrbs.newClientOrb(2000, 2000);
        try {
            int n = script.stream("contact").frames().size();
            assertEquals(n, EsgmConnection.inNamingService(orb, naming, "ESGM").pull("contact", 0, 0).frames.length);
            String corbaname = naming.replace("corbaloc::", "corbaname::").replace("/NameService", "#ESGM");
            assertEquals(n, EsgmConnection.atUrl(orb, corbaname).pull("contact", 0, 0).frames.length);
            EsgmUnavailableException e = assertThrows(EsgmUnavailableException.class,
                    () -> EsgmConnection.inNamingService(orb, naming, "NoSuchESGM").listStreams());
            assertTrue(e.getMessage().contains("'NoSuchESGM'") && e.getMessage().contains("not bound"), e.getMessage());
        } finally {
            orb.shutdown(false);
            orb.destroy();
        }
    }

    @Test
    @Timeout(120)
    void theModuleFindsTheEsgmByName(@TempDir Path store) throws Exception {
        try (RmiFixture rmi = new RmiFixture(store)) {
            Map<String, String> p = MonitoringPipelineTest.parameters(null, rmi.url());
            p.remove("ESGM");
            p.put("NamingService", naming);
            p.put("ESGMName", "ESGM");
            BehaviourMonitoringModuleESGM m = new BehaviourMonitoringModuleESGM(ParameterProvider.of(p,
                    "BehaviourMonitoringModule"));
            try {
                MonitoringPipelineTest.awaitStored(m, 2, 60_000);
                assertEquals(List.of(), m.getWarnings());
            } finally {
                m.stopModule();
            }
            SessionAssertions.assertRecorded(script, rmi.space(LiftingSession.BEHAVIOUR), MonitoringPipelineTest.PRE,
                    MonitoringPipelineTest.POST);
        }
    }
}
