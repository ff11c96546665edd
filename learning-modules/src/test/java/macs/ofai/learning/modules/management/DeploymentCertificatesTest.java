package macs.ofai.learning.modules.management;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.math.BigInteger;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.security.cert.X509Certificate;
import java.time.Duration;
import java.time.Instant;
import java.util.List;
import java.util.Set;

import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.io.TempDir;

/**
 * The deployment's certificates made with keytool (DESIGN.md 9): a CA and per host a PKCS12 key
 * store whose certificate the CA issued for the host's addresses, valid for the documented time,
 * private files readable by their owner only; nothing replaced unless named; a revoked host's
 * certificates on every host's deny list, so that its key store no longer loads.
 */
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class DeploymentCertificatesTest {

    @TempDir
    static Path dir;

    private static DeploymentCertificates certs() {
        return new DeploymentCertificates(dir.resolve("lab"));
    }

    private static String mode(Path p) throws Exception {
        return PosixFilePermissions.toString(Files.getPosixFilePermissions(p));
    }

    private static long days(Instant from, Instant to) {
        return Duration.between(from, to).toDays();
    }

    @Test
    @Order(1)
    void aCaAndAHostWithPrivateFilesAndTheDocumentedValidity() throws Exception {
        X509Certificate ca = certs().createCa("lab", DeploymentCertificates.CA_DAYS, false);
        assertTrue(ca.getBasicConstraints() >= 0, "a CA certificate");
        assertEquals(DeploymentCertificates.CA_DAYS, days(ca.getNotBefore().toInstant(), ca.getNotAfter().toInstant()));
        X509Certificate host = certs().createHost("learner", List.of("10.77.0.2", "learner.lab"),
                DeploymentCertificates.HOST_DAYS, null, false);
        assertEquals(-1, host.getBasicConstraints(), "not a CA");
        assertEquals(DeploymentCertificates.HOST_DAYS, days(host.getNotBefore().toInstant(), host.getNotAfter().toInstant()));
        assertEquals(ca.getSubjectX500Principal(), host.getIssuerX500Principal());
        assertTrue(host.getExtendedKeyUsage().containsAll(List.of("1.3.6.1.5.5.7.3.1", "1.3.6.1.5.5.7.3.2")),
                "server and client authentication");
        assertEquals(Set.of(List.of(7, "10.77.0.2"), List.of(2, "learner.lab")), Set.copyOf(host.getSubjectAlternativeNames()));
        Path folder = certs().hostFolder("learner");
        assertEquals("rw-------", mode(folder.resolve(DeploymentCertificates.KEY_STORE)));
        assertEquals("rw-------", mode(folder.resolve(DeploymentCertificates.PASSWORD)));
        assertEquals("rwx------", mode(folder));
        assertEquals("rw-------", mode(dir.resolve("lab/ca/ca.p12")));
        assertEquals("rwx------", mode(dir.resolve("lab/ca")));
        DeploymentTls tls = DeploymentTls.load(TlsSettings.fromFolder(folder));
        assertEquals(host, tls.certificate());
        try (var staging = Files.list(dir.resolve("lab"))) {
            assertFalse(staging.anyMatch(p -> p.getFileName().toString().contains("staging")), "no staging folder left");
        }
    }

    @Test
    @Order(2)
    void nothingIsReplacedUnlessNamed() throws Exception {
        Path folder = certs().hostFolder("learner");
        byte[] before = Files.readAllBytes(folder.resolve(DeploymentCertificates.KEY_STORE));
        CertificatesException e = assertThrows(CertificatesException.class, () -> certs().createHost("learner",
                List.of("10.77.0.2"), 30, null, false));
        assertTrue(e.getMessage().contains(folder + " exists") && e.getMessage().contains("--renew"), e.getMessage());
        assertTrue(java.util.Arrays.equals(before, Files.readAllBytes(folder.resolve(DeploymentCertificates.KEY_STORE))));
        CertificatesException ca = assertThrows(CertificatesException.class, () -> certs().createCa("lab", 10, false));
        assertTrue(ca.getMessage().contains("--renew"), ca.getMessage());
    }

    @Test
    @Order(3)
    void aRenewedHostKeepsItsOldFolderBeside() throws Exception {
        BigInteger old = DeploymentTls.load(TlsSettings.fromFolder(certs().hostFolder("learner"))).certificate()
                .getSerialNumber();
        X509Certificate renewed = certs().createHost("learner", List.of("10.77.0.2"), 30, null, true);
        assertNotEquals(old, renewed.getSerialNumber());
        try (var list = Files.list(dir.resolve("lab"))) {
            Path aside = list.filter(p -> p.getFileName().toString().startsWith("learner.replaced-")).findFirst().orElseThrow();
            assertEquals(old, DeploymentTls.load(TlsSettings.fromFolder(aside)).certificate().getSerialNumber());
        }
    }

    @Test
    @Order(4)
    void aRevokedHostIsDeniedEverywhere() throws Exception {
        certs().createHost("robot", List.of("10.77.0.3"), 30, null, false);
        Set<BigInteger> denied = certs().revoke("learner");
        assertEquals(2, denied.size(), "the first certificate and the renewed one");
        for (Path list : List.of(certs().deniedSerials(), certs().hostFolder("robot").resolve(DeploymentCertificates.DENIED_SERIALS),
                certs().hostFolder("learner").resolve(DeploymentCertificates.DENIED_SERIALS))) {
            String text = Files.readString(list);
            for (BigInteger s : denied) {
                assertTrue(text.contains(s.toString(16) + "    # learner, revoked"), list + ":\n" + text);
            }
        }
        TlsSetupException e = assertThrows(TlsSetupException.class, () -> DeploymentTls.load(
                TlsSettings.fromFolder(certs().hostFolder("learner"))));
        assertTrue(e.getMessage().contains("is on the deny list"), e.getMessage());
        DeploymentTls.load(TlsSettings.fromFolder(certs().hostFolder("robot"))); // the others still load
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        certs().list(new PrintStream(out, true, StandardCharsets.UTF_8));
        String table = out.toString(StandardCharsets.UTF_8);
        assertEquals(2, table.lines().filter(l -> l.contains("\tlearner\t") && l.endsWith("\tdenied")).count(), table);
        assertEquals(1, table.lines().filter(l -> l.contains("\trobot\t") && l.endsWith("\tvalid")).count(), table);
    }

    @Test
    @Order(5)
    void badNamesAreRefused() {
        assertTrue(assertThrows(CertificatesException.class, () -> certs().createHost("../x", List.of("10.0.0.1"), 30,
                null, false)).getMessage().contains("host name '../x'"));
        assertTrue(assertThrows(CertificatesException.class, () -> certs().createHost("ca", List.of("10.0.0.1"), 30,
                null, false)).getMessage().contains("not 'ca'"));
        assertTrue(assertThrows(CertificatesException.class, () -> certs().createHost("x", List.of("10.0.0.1,dns:evil"),
                30, null, false)).getMessage().contains("is not an IP address"));
        assertTrue(assertThrows(CertificatesException.class, () -> certs().revoke("nobody")).getMessage()
                .contains("no certificate was issued to 'nobody'"));
    }

    @Test
    @Order(6)
    void aDeploymentGetsWhatItsHostsLackAndKeepsTheRest() throws Exception {
        Path config = dir.resolve("deploy/config");
        Files.createDirectories(config.resolve("deployments"));
        Files.createDirectories(dir.resolve("deploy/dtd"));
        Files.copy(macs.ofai.learning.modules.it.Workspace.root().resolve("dtd/deployment.dtd"),
                dir.resolve("deploy/dtd/deployment.dtd"));
        Files.copy(macs.ofai.learning.modules.it.Workspace.root().resolve("dtd/moduleConfig.dtd"),
                dir.resolve("deploy/dtd/moduleConfig.dtd"));
        Files.writeString(config.resolve("asm.xml"), """
                <?xml version="1.0"?>
                <LAModule>
                  <Type>macs.ofai.learning.modules.ApplicationSpacesModule</Type>
                  <RegistryHost>10.77.0.2</RegistryHost>
                  <ID>ApplicationSpacesModule</ID>
                  <Parameters><Parameter name="ID">x</Parameter></Parameters>
                </LAModule>
                """);
        Path file = config.resolve("deployments/two.xml");
        Files.writeString(file, """
                <?xml version="1.0"?>
                <Deployment name="two" registry="10.77.0.2">
                  <Host name="learner" address="10.77.0.2"/>
                  <Host name="planner" address="10.77.0.4"/>
                  <Module config="../asm.xml" host="learner"/>
                </Deployment>
                """);
        Path out = dir.resolve("deploy/var/certs/two");
        ByteArrayOutputStream o = new ByteArrayOutputStream();
        ByteArrayOutputStream e = new ByteArrayOutputStream();
        assertEquals(0, DeploymentCertificates.run(new String[] {"--deployment", file.toString()},
                new PrintStream(o, true, StandardCharsets.UTF_8), new PrintStream(e, true, StandardCharsets.UTF_8)),
                e.toString(StandardCharsets.UTF_8));
        String first = o.toString(StandardCharsets.UTF_8);
        assertTrue(first.contains("made CA CN=two deployment CA"), first);
        assertTrue(first.contains("<Parameter name=\"TlsKeyStore\">../var/certs/two/learner/keystore.p12</Parameter>"), first);
        byte[] planner = Files.readAllBytes(out.resolve("planner/keystore.p12"));
        o.reset();
        assertEquals(0, DeploymentCertificates.run(new String[] {"--deployment", file.toString()},
                new PrintStream(o, true, StandardCharsets.UTF_8), new PrintStream(e, true, StandardCharsets.UTF_8)));
        assertTrue(o.toString(StandardCharsets.UTF_8).contains("kept " + out.resolve("planner")), o.toString(StandardCharsets.UTF_8));
        assertTrue(java.util.Arrays.equals(planner, Files.readAllBytes(out.resolve("planner/keystore.p12"))));
    }
}
