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
import org.junit.jupiter.api.TestInstance;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.esgm.iiop.IiopTransport;
import macs.ofai.learning.esgm.simulator.EsgmSimulator;
import macs.ofai.learning.modules.management.TestCertificates;
import macs.ofai.tools.ParameterException;
import macs.ofai.tools.ParameterProvider;

/**
 * The ESGM link over TLS (DESIGN.md 9, 10): the simulator serving IIOP over the deployment's TLS
 * only (JacORB's SSL support with the deployment's socket factories) is read by a member over TLS
 * 1.3; a host of another deployment and a plain-IIOP client are refused and the refusal is logged;
 * the monitor refuses at start a plain ESGM that is not on loopback (unless opted out) and a TLS
 * one in a JVM without TLS settings. The TLS ends run as JVMs of their own (a JVM that speaks TLS
 * speaks it on every endpoint).
 */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
class IiopTlsTest {

    @TempDir
    static Path dir;
    private TestCertificates certs;
    private JavaProcess sim;
    private String url;

    @BeforeAll
    void start() throws Exception {
        certs = TestCertificates.get();
        int port = EsgmSimulator.freePort("127.0.0.1");
        sim = new JavaProcess("EsgmSimulator", dir, List.of(), EsgmSimulator.class.getName(), "--port",
                Integer.toString(port), "--speed", "0", "--tls", certs.labHost("server").toString());
        url = sim.awaitLine(l -> l.startsWith("corbaloc:"), 60_000);
        assertEquals("corbaloc:ssliop:1.2@127.0.0.1:" + port + "/ESGM", url);
    }

    @AfterAll
    void stop() {
        if (sim != null) {
            sim.close();
        }
    }

    private String probe(String key, String location) throws Exception {
        try (JavaProcess p = new JavaProcess("EsgmProbe", dir, List.of(), EsgmProbe.class.getName(), key, location)) {
            assertEquals(0, p.awaitExit(60_000), p.output());
            return p.output().lines().filter(l -> l.startsWith("streams:")).findFirst().orElseThrow(() ->
                    new AssertionError(p.output()));
        }
    }

    @Test
    @Timeout(120)
    void aMemberReadsTheEsgmOverTls() throws Exception {
        String line = probe(certs.labHost("client").toString(), url);
        assertTrue(line.startsWith("streams: OK "), line);
    }

    @Test
    @Timeout(120)
    void aHostOfAnotherDeploymentIsRefusedAndLogged() throws Exception {
        String line = probe(certs.other.hostFolder("intruder").toString(), url);
        assertTrue(line.startsWith("streams: REFUSED"), line);
        sim.awaitLine(l -> l.contains("TLS refused a connection from") && l.contains("certificate_unknown"), 20_000);
    }

    @Test
    @Timeout(120)
    void plainIiopToTheTlsPortIsRefusedAndLogged() throws Exception {
        String plain = url.replace("corbaloc:ssliop:1.2@", "corbaloc::");
        String line = probe("none", plain);
        assertTrue(line.startsWith("streams: REFUSED"), line);
        sim.awaitLine(l -> l.contains("TLS refused a connection from") && l.contains("not TLS"), 20_000);
    }

    private static Map<String, String> monitor(String parameter, String location, String... more) {
        java.util.Map<String, String> p = new java.util.LinkedHashMap<>(Map.of(parameter, location, "StartMonitoring",
                "false"));
        for (int i = 0; i < more.length; i += 2) {
            p.put(more[i], more[i + 1]);
        }
        return p;
    }

    @Test
    void theMonitorRefusesAPlainEsgmOffLoopbackNamingTheParameter() {
        ParameterException e = assertThrows(ParameterException.class, () -> new BehaviourMonitoringModuleESGM(
                ParameterProvider.of(monitor("ESGM", "corbaloc::10.255.0.9:20570/ESGM"), "m")));
        assertTrue(e.getMessage().contains("parameter ESGM") && e.getMessage().contains("not a loopback address")
                && e.getMessage().contains("PlainIiopOnNetwork"), e.getMessage());
        ParameterException n = assertThrows(ParameterException.class, () -> new BehaviourMonitoringModuleESGM(
                ParameterProvider.of(monitor("NamingService", "corbaloc::10.255.0.9:2809/NameService"), "m")));
        assertTrue(n.getMessage().contains("parameter NamingService"), n.getMessage());
    }

    @Test
    void theMonitorRefusesTlsWithoutTlsSettings() {
        ParameterException e = assertThrows(ParameterException.class, () -> new BehaviourMonitoringModuleESGM(
                ParameterProvider.of(monitor("ESGM", "corbaloc:ssliop:10.255.0.9:20570/ESGM"), "m")));
        assertTrue(e.getMessage().contains("asks for TLS") && e.getMessage().contains("TlsKeyStore"), e.getMessage());
    }

    @Test
    void theOptOutIsAccepted() throws Exception {
        BehaviourMonitoringModuleESGM m = new BehaviourMonitoringModuleESGM(ParameterProvider.of(
                monitor("ESGM", "corbaloc::10.255.0.9:20570/ESGM", "PlainIiopOnNetwork", "true"), "m"));
        m.stopModule();
    }

    @Test
    @Timeout(120)
    void anSsliopUrlWithoutGiopVersionStillSpeaksTls() throws Exception {
        // JacORB 3.9 alone would read it as GIOP 1.0, lose the SSL component and connect in plain IIOP
        String line = probe(certs.labHost("client").toString(), url.replace("ssliop:1.2@", "ssliop:"));
        assertTrue(line.startsWith("streams: OK "), line);
        assertEquals("corbaloc:ssliop:1.2@h:1,iiop:h:2/K", IiopTransport.giop12ForSsliop("corbaloc:ssliop:h:1,iiop:h:2/K"));
        assertEquals("corbaname:ssliop:1.0@h:1#N", IiopTransport.giop12ForSsliop("corbaname:ssliop:1.0@h:1#N"));
    }

    @Test
    void endpointsAreReadFromCorbalocAndCorbanameUrls() {
        assertEquals(List.of(new IiopTransport.Endpoint("10.1.2.3", true)),
                IiopTransport.endpoints("corbaloc:ssliop:10.1.2.3:20570/ESGM"));
        assertEquals(List.of(new IiopTransport.Endpoint("127.0.0.1", false), new IiopTransport.Endpoint("h", false)),
                IiopTransport.endpoints("corbaloc::127.0.0.1:1,iiop:1.2@h:2/K"));
        assertEquals(List.of(new IiopTransport.Endpoint("::1", false)), IiopTransport.endpoints("corbaname::[::1]:2809#ESGM"));
        assertEquals(List.of(), IiopTransport.endpoints("IOR:0001"));
    }
}
