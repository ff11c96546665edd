package macs.ofai.learning.modules.it;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.rmi.RemoteException;
import java.rmi.registry.LocateRegistry;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInstance;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.modules.management.TestCertificates;

/**
 * RMI over the deployment's TLS on one machine (the multi-host test in esgm-bridge does the same
 * across network namespaces): an ApplicationSpacesModule under ModuleManager with TLS settings; a
 * member adds and reads; an outsider without a certificate, with one of another CA, with an expired
 * one, and a plain-RMI client can neither list the registry nor read, add or stop; the module logs
 * each refusal; nothing the outsiders sent is stored; a hostile object sent by a member is still
 * rejected by the deserialisation filter.
 */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class TlsRmiIT {

    @TempDir
    static Path dir;
    private ModuleProcesses procs;
    private TestCertificates certs;
    private ModuleProcesses.Launched module;
    private String registry;
    private Path stub;

    @BeforeAll
    void start() throws Exception {
        certs = TestCertificates.get();
        procs = new ModuleProcesses(dir.resolve("logs"));
        registry = "127.0.0.1:" + procs.port();
        Path server = certs.labHost("server");
        Path config = ModuleProcesses.write(dir.resolve("asm.xml"), String.join("\n", "<?xml version=\"1.0\"?>",
                "<LAModule>", "  <Type>macs.ofai.learning.modules.ApplicationSpacesModule</Type>",
                "  <RegistryHost>127.0.0.1</RegistryHost>", "  <ID>ApplicationSpacesModule</ID>", "  <Parameters>",
                "    <Parameter name=\"ID\">tls</Parameter>",
                "    <Parameter name=\"ModuleLocationWriter\">" + dir.resolve("store") + "</Parameter>",
                "    <Parameter name=\"MediatypeWriter\">filesystem</Parameter>",
                "    <Parameter name=\"ApplicationSpacesModuleWriterPackage\">DEFAULT</Parameter>",
                "    <Parameter name=\"TlsKeyStore\">" + server.resolve("keystore.p12") + "</Parameter>",
                "    <Parameter name=\"TlsTrustStore\">" + server.resolve("truststore.p12") + "</Parameter>",
                "    <Parameter name=\"TlsPasswordFile\">" + server.resolve("password") + "</Parameter>",
                "  </Parameters>", "</LAModule>", ""));
        module = procs.startModule(config);
        assertTrue(module.output().contains("over TLS 1.3 as CN=server"), module.output());
        stub = dir.resolve("asm.stub");
        assertEquals("save-stub: OK", member("save-stub", "ApplicationSpacesModule", stub.toString()).substring(0, 13));
    }

    @AfterAll
    void stop() {
        procs.close();
    }

    /** Runs the probe as a member (host "client") and returns its one line of output. */
    private String member(String... command) throws Exception {
        List<String> args = new ArrayList<>(List.of("member", certs.labHost("client").toString(), registry));
        args.addAll(List.of(command));
        ModuleProcesses.Launched p = procs.launch("member-" + command[0], TlsProbe.class.getName(), args.toArray(String[]::new));
        assertEquals(0, p.waitFor(Duration.ofSeconds(60)), p.output());
        return p.output().lines().filter(l -> l.startsWith(command[0] + ":")).findFirst()
                .orElseThrow(() -> new AssertionError(p.output()));
    }

    /** Runs the probe as an outsider; @return its output */
    private String intruder(String name, String key, String transport) throws Exception {
        ModuleProcesses.Launched p = procs.launch("intruder-" + name, TlsProbe.class.getName(), "intruder", key,
                certs.labHost("client").toString(), transport, registry, stub.toString(), "space");
        assertEquals(0, p.waitFor(Duration.ofSeconds(90)), p.output());
        return p.output();
    }

    private static void assertAllRefused(String output) {
        for (String op : List.of("list", "read", "add", "stop")) {
            assertTrue(output.lines().anyMatch(l -> l.startsWith(op + ": REFUSED")), op + " is refused:\n" + output);
        }
    }

    private void awaitServerLog(String text) throws InterruptedException {
        ModuleProcesses.await("the module to log '" + text + "':\n" + module.output(), Duration.ofSeconds(20),
                () -> module.output().contains(text));
    }

    @Test
    @Order(1)
    void aMemberAddsAndReads() throws Exception {
        assertEquals("add: OK ts-member", member("add", "ApplicationSpacesModule", "space", "ts-member"));
        assertEquals("count: OK 1", member("count", "ApplicationSpacesModule", "space"));
        assertEquals("list: OK [ApplicationSpacesModule]", member("list"));
    }

    @Test
    @Order(2)
    void withoutCertificateNothingWorksAndTheRefusalIsLogged() throws Exception {
        assertAllRefused(intruder("none", "none", "tls"));
        awaitServerLog("no client certificate");
    }

    @Test
    @Order(3)
    void aCertificateOfAnotherCaIsRefused() throws Exception {
        assertAllRefused(intruder("other-ca", certs.other.hostFolder("intruder").toString(), "tls"));
        awaitServerLog("the certificate is not one of the deployment's CA");
    }

    @Test
    @Order(4)
    void anExpiredCertificateIsRefused() throws Exception {
        assertAllRefused(intruder("expired", certs.labHost("expired").toString(), "tls"));
        awaitServerLog("the certificate expired");
    }

    @Test
    @Order(5)
    void plainRmiIsRefused() throws Exception {
        assertAllRefused(intruder("plain", "none", "plain"));
        awaitServerLog("not TLS: plain RMI");
        // and from this JVM, which speaks plain RMI
        assertThrows(RemoteException.class, () -> LocateRegistry.getRegistry("127.0.0.1", procs.port()).list());
    }

    @Test
    @Order(6)
    void nothingTheOutsidersSentIsStored() throws Exception {
        assertEquals("count: OK 1", member("count", "ApplicationSpacesModule", "space"));
        try (var walk = Files.walk(dir.resolve("store"))) {
            assertFalse(walk.anyMatch(p -> p.getFileName().toString().contains("intruded")), "an outsider's set on disk");
        }
    }

    @Test
    @Order(7)
    void aHostileObjectFromAMemberIsStillRejectedByTheFilter() throws Exception {
        Path marker = dir.resolve("marker");
        String line = member("hostile", "ApplicationSpacesModule", "space", marker.toString());
        assertTrue(line.startsWith("hostile: REFUSED") && line.contains("REJECTED"), line);
        assertFalse(Files.exists(marker), "the payload was instantiated in the module");
        assertEquals("count: OK 1", member("count", "ApplicationSpacesModule", "space"));
    }

    @Test
    @Order(8)
    void stopModuleIsNoRemoteMethodEvenForAMember() throws Exception {
        String line = member("stop", "ApplicationSpacesModule");
        assertTrue(line.startsWith("stop: REFUSED") && line.contains("unrecognized method hash"), line);
        assertTrue(module.process().isAlive());
    }
}
