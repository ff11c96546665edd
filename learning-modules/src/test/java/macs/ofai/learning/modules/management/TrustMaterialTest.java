package macs.ofai.learning.modules.management;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.attribute.PosixFilePermissions;
import java.security.KeyStore;
import java.security.cert.CertificateFactory;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Trust material is checked at start (issue 28, item 4): whoever can write a host's trust store
 * can add a CA of their own, so a store, password file or deny list that the group or others may
 * write, that another user owns, or that lies in a folder others may write, is refused naming the
 * file; and so is a PKCS12 store without a MAC (a password-less one loads with any password). The
 * certificate tool sets its modes whatever the umask.
 */
class TrustMaterialTest {

    private static TestCertificates certs;

    @TempDir
    Path dir;

    @BeforeAll
    static void certificates() throws Exception {
        certs = TestCertificates.get();
    }

    /** A copy of host "server"'s folder, modes kept. */
    private Path host() throws Exception {
        Path from = certs.labHost("server");
        Path to = dir.resolve("server");
        Files.createDirectory(to);
        Files.setPosixFilePermissions(to, PosixFilePermissions.fromString("rwx------"));
        try (var files = Files.list(from)) {
            for (Path f : files.toList()) {
                Files.copy(f, to.resolve(f.getFileName().toString()), StandardCopyOption.COPY_ATTRIBUTES);
            }
        }
        DeploymentTls.load(TlsSettings.fromFolder(to)); // the copy is good as it is
        return to;
    }

    private static TlsSetupException refused(Path host) {
        return assertThrows(TlsSetupException.class, () -> DeploymentTls.load(TlsSettings.fromFolder(host)));
    }

    @Test
    void aTrustStoreOthersMayWriteIsRefused() throws Exception {
        Path host = host();
        Path trust = host.resolve(DeploymentCertificates.TRUST_STORE);
        Files.setPosixFilePermissions(trust, PosixFilePermissions.fromString("rw-rw-rw-"));
        TlsSetupException e = refused(host);
        assertTrue(e.getMessage().contains(trust.toString()) && e.getMessage().contains("written by others"),
                e.getMessage());
        assertEquals("TlsTrustStore", e.getParameter(), e.getMessage());
        Files.setPosixFilePermissions(trust, PosixFilePermissions.fromString("rw-rw-r--"));
        refused(host);
        Files.setPosixFilePermissions(trust, PosixFilePermissions.fromString("rw-r--r--"));
        DeploymentTls.load(TlsSettings.fromFolder(host));
    }

    @Test
    void aFolderOthersMayWriteIsRefused() throws Exception {
        Path host = host();
        Files.setPosixFilePermissions(host, PosixFilePermissions.fromString("rwxrwxrwx"));
        TlsSetupException e = refused(host);
        assertTrue(e.getMessage().contains("the folder " + host) && e.getMessage().contains("chmod go-w"), e.getMessage());
    }

    @Test
    void aDenyListOthersMayWriteIsRefused() throws Exception {
        Path host = host();
        Path denied = host.resolve(DeploymentCertificates.DENIED_SERIALS);
        Files.setPosixFilePermissions(denied, PosixFilePermissions.fromString("rw-rw-rw-"));
        TlsSetupException e = refused(host);
        assertTrue(e.getMessage().contains(denied.toString()), e.getMessage());
    }

    @Test
    void storesOfAnotherUserAreRefused() throws Exception {
        Path host = host();
        Path trust = host.resolve(DeploymentCertificates.TRUST_STORE);
        org.junit.jupiter.api.Assumptions.assumeTrue("root".equals(System.getProperty("user.name")),
                "giving a file to another user needs root (CI runs as root): skipped");
        var nobody = trust.getFileSystem().getUserPrincipalLookupService().lookupPrincipalByName("nobody");
        Files.setOwner(trust, nobody);
        TlsSetupException e = refused(host);
        assertTrue(e.getMessage().contains("belongs to nobody"), e.getMessage());
    }

    @Test
    void aPasswordLessTrustStoreWithAnotherCaIsRefused() throws Exception {
        Path host = host();
        // what an attacker who can write the file puts there: their own CA, no MAC, no password needed
        KeyStore planted = KeyStore.getInstance("PKCS12");
        planted.load(null, null);
        planted.setCertificateEntry("ca", CertificateFactory.getInstance("X.509").generateCertificate(
                new ByteArrayInputStream(Files.readAllBytes(certs.other.caCertificate()))));
        Path trust = host.resolve(DeploymentCertificates.TRUST_STORE);
        try (OutputStream o = Files.newOutputStream(trust)) {
            planted.store(o, null);
        }
        assertFalse(Pkcs12.hasMac(Files.readAllBytes(trust)));
        // the JDK alone would take it, with the host's password
        KeyStore.getInstance("PKCS12").load(Files.newInputStream(trust), "not the password".toCharArray());
        TlsSetupException e = refused(host);
        assertTrue(e.getMessage().contains("without an integrity check") && e.getMessage().contains(trust.toString()),
                e.getMessage());
        assertTrue(Pkcs12.hasMac(Files.readAllBytes(certs.labHost("server").resolve(DeploymentCertificates.TRUST_STORE))));
        assertTrue(Pkcs12.hasMac(Files.readAllBytes(certs.labHost("server").resolve(DeploymentCertificates.KEY_STORE))));
        assertFalse(Pkcs12.hasMac(new byte[] {0x30, (byte) 0x82, 0x7f}), "cut short");
        assertFalse(Pkcs12.hasMac(new byte[0]));
    }

    @Test
    void certsSetsItsModesWhateverTheUmask() throws Exception {
        Path deployment = dir.resolve("var/certs/lab");
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        String cp = System.getProperty("java.class.path");
        for (List<String> args : List.of(List.of("ca"), List.of("host", "learner", "127.0.0.1"))) {
            List<String> cmd = new ArrayList<>(List.of(java, "-cp", cp, DeploymentCertificates.class.getName(),
                    deployment.toString()));
            cmd.addAll(args);
            String line = String.join(" ", cmd.stream().map(a -> "'" + a.replace("'", "'\\''") + "'").toList());
            Process p = new ProcessBuilder("sh", "-c", "umask 000; exec " + line).redirectErrorStream(true).start();
            String out = new String(p.getInputStream().readAllBytes());
            assertTrue(p.waitFor(120, TimeUnit.SECONDS), out);
            assertEquals(0, p.exitValue(), out);
        }
        try (var all = Files.walk(dir.resolve("var"))) {
            for (Path p : all.toList()) {
                String mode = PosixFilePermissions.toString(Files.getPosixFilePermissions(p));
                assertEquals('-', mode.charAt(4), p + " is group-writable: " + mode);
                assertEquals('-', mode.charAt(7), p + " is writable by others: " + mode);
            }
        }
        assertEquals("rwx------", PosixFilePermissions.toString(Files.getPosixFilePermissions(deployment)));
        DeploymentTls.load(TlsSettings.fromFolder(deployment.resolve("learner")));
    }
}
