package macs.ofai.learning.modules.management;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.modules.management.ModuleManagerCheckTest.Run;

/**
 * How ModuleManager chooses a module's transport (DESIGN.md 9): a non-loopback RegistryHost without
 * TLS settings is refused at start, naming the config, the line and the parameter; the opt-out
 * warns; TLS settings are checked at start (complete, readable, private, the right password, a
 * certificate of the trust store's CA that is valid and not denied), each fault named.
 */
class ModuleManagerTlsTest {

    /** An address that is not loopback and (almost surely) not this machine's. */
    private static final String NETWORK_HOST = "10.255.0.9";

    @TempDir
    static Path dir;
    private static TestCertificates certs;
    private static Path server;

    @BeforeAll
    static void certificates() throws Exception {
        certs = TestCertificates.get();
        server = copyHost("server");
    }

    /** A copy of a lab host folder beside the configs (so that paths can be relative). */
    private static Path copyHost(String host) throws IOException {
        Path to = dir.resolve("tls").resolve(host);
        Files.createDirectories(to);
        try (var files = Files.list(certs.labHost(host))) {
            for (Path f : files.toList()) {
                Files.copy(f, to.resolve(f.getFileName()), java.nio.file.StandardCopyOption.COPY_ATTRIBUTES);
            }
        }
        return to;
    }

    /** Writes a config of a new ApplicationSpacesModule at {@code host} with these extra parameters. */
    private static Path config(String name, String host, String... parameters) throws IOException {
        List<String> lines = new ArrayList<>(List.of("<?xml version=\"1.0\"?>", "<LAModule>",
                "  <Type>macs.ofai.learning.modules.ApplicationSpacesModule</Type>",
                "  <RegistryHost>" + host + "</RegistryHost>", "  <ID>ApplicationSpacesModule</ID>", "  <Parameters>",
                "    <Parameter name=\"ID\">tls</Parameter>"));
        for (int i = 0; i < parameters.length; i += 2) {
            lines.add("    <Parameter name=\"" + parameters[i] + "\">" + parameters[i + 1] + "</Parameter>");
        }
        lines.add("  </Parameters>");
        lines.add("</LAModule>");
        Path f = dir.resolve(name + ".xml");
        Files.write(f, lines);
        return f;
    }

    private static String[] tls(String host) {
        return new String[] {"TlsKeyStore", "tls/" + host + "/keystore.p12", "TlsTrustStore", "tls/" + host + "/truststore.p12",
            "TlsPasswordFile", "tls/" + host + "/password", "TlsDeniedSerials", "tls/" + host + "/denied-serials.txt"};
    }

    @Test
    void aNetworkHostWithoutKeyStoreIsRefusedNamingTheParameter() throws IOException {
        Path f = config("plain-network", NETWORK_HOST);
        Run r = ModuleManagerCheckTest.run("-r", f.toString());
        assertEquals(ModuleManager.CONFIG_ERROR, r.status(), r.out());
        assertTrue(r.err().contains(f + " line 4: RegistryHost " + NETWORK_HOST + " is not a loopback address"), r.err());
        assertTrue(r.err().contains("parameter TlsKeyStore is missing"), r.err());
        assertTrue(r.err().contains("PlainRmiOnNetwork"), r.err());
        // and at start, before anything listens
        Run start = ModuleManagerCheckTest.run(f.toString());
        assertEquals(ModuleManager.CONFIG_ERROR, start.status());
        assertTrue(start.err().contains("parameter TlsKeyStore is missing"), start.err());
    }

    @Test
    void theOptOutIsAllowedWithAWarningNamingIt() throws IOException {
        Path f = config("opt-out", NETWORK_HOST, "PlainRmiOnNetwork", "true");
        Run r = ModuleManagerCheckTest.run("-r", f.toString());
        assertEquals(ModuleManager.OK, r.status(), r.err());
        assertTrue(r.err().contains("WARNING: " + f + " line 8: parameter PlainRmiOnNetwork is true"), r.err());
        assertTrue(r.err().contains("closed lab network only"), r.err());
    }

    @Test
    void loopbackNeedsNoCertificates() throws IOException {
        Run r = ModuleManagerCheckTest.run("-r", config("loopback", "127.0.0.1").toString());
        assertEquals(ModuleManager.OK, r.status(), r.err());
        assertEquals("", r.err());
    }

    @Test
    void tlsSettingsRelativeToTheConfigAreLoadedAtTheReadTest() throws IOException {
        Run r = ModuleManagerCheckTest.run("-r", config("tls-ok", NETWORK_HOST, tls("server")).toString());
        assertEquals(ModuleManager.OK, r.status(), r.err());
        assertTrue(r.out().contains("over TLS as CN=server"), r.out());
        assertFalse((r.out() + r.err()).contains(Files.readString(server.resolve("password")).strip()),
                "the password appears nowhere");
    }

    @Test
    void incompleteTlsSettingsAreNamed() throws IOException {
        Path f = config("tls-incomplete", NETWORK_HOST, "TlsKeyStore", "tls/server/keystore.p12");
        Run r = ModuleManagerCheckTest.run("-r", f.toString());
        assertEquals(ModuleManager.CONFIG_ERROR, r.status());
        assertTrue(r.err().contains(f + " line 8: parameter TlsKeyStore: TLS needs") && r.err().contains(
                "TlsTrustStore is missing"), r.err());
        Path g = config("tls-no-password", NETWORK_HOST, "TlsKeyStore", "tls/server/keystore.p12", "TlsTrustStore",
                "tls/server/truststore.p12");
        Run s = ModuleManagerCheckTest.run("-r", g.toString());
        assertEquals(ModuleManager.CONFIG_ERROR, s.status());
        assertTrue(s.err().contains("exactly one of TlsPasswordFile") && s.err().contains("TlsPasswordEnv"), s.err());
    }

    @Test
    void aWrongPasswordIsNamedAndNeverShown() throws IOException {
        Path pw = dir.resolve("wrong-password");
        Files.writeString(pw, "not-the-password\n");
        Files.setPosixFilePermissions(pw, PosixFilePermissions.fromString("rw-------"));
        Path f = config("tls-wrong", NETWORK_HOST, "TlsKeyStore", "tls/server/keystore.p12", "TlsTrustStore",
                "tls/server/truststore.p12", "TlsPasswordFile", "wrong-password");
        Run r = ModuleManagerCheckTest.run("-r", f.toString());
        assertEquals(ModuleManager.CONFIG_ERROR, r.status());
        assertTrue(r.err().contains(f + " line 8: parameter TlsKeyStore") && r.err().contains("wrong password"), r.err());
        assertFalse(r.err().contains("not-the-password"), r.err());
    }

    @Test
    void aPasswordFileOthersCanReadIsRefused() throws IOException {
        Path pw = dir.resolve("open-password");
        Files.copy(server.resolve("password"), pw, java.nio.file.StandardCopyOption.REPLACE_EXISTING);
        Files.setPosixFilePermissions(pw, PosixFilePermissions.fromString("rw-r--r--"));
        Path f = config("tls-open", NETWORK_HOST, "TlsKeyStore", "tls/server/keystore.p12", "TlsTrustStore",
                "tls/server/truststore.p12", "TlsPasswordFile", "open-password");
        Run r = ModuleManagerCheckTest.run("-r", f.toString());
        assertEquals(ModuleManager.CONFIG_ERROR, r.status());
        assertTrue(r.err().contains(f + " line 10: parameter TlsPasswordFile") && r.err().contains("chmod 600"), r.err());
    }

    @Test
    void anUnsetPasswordVariableIsNamed() throws IOException {
        Path f = config("tls-env", NETWORK_HOST, "TlsKeyStore", "tls/server/keystore.p12", "TlsTrustStore",
                "tls/server/truststore.p12", "TlsPasswordEnv", "MACS_TEST_SURELY_UNSET_PASSWORD");
        Run r = ModuleManagerCheckTest.run("-r", f.toString());
        assertEquals(ModuleManager.CONFIG_ERROR, r.status());
        assertTrue(r.err().contains("parameter TlsPasswordEnv: environment variable MACS_TEST_SURELY_UNSET_PASSWORD is"
                + " not set"), r.err());
    }

    @Test
    void anExpiredOwnCertificateIsRefusedAtStart() throws IOException {
        copyHost("expired");
        Run r = ModuleManagerCheckTest.run("-r", config("tls-expired", NETWORK_HOST, tls("expired")).toString());
        assertEquals(ModuleManager.CONFIG_ERROR, r.status());
        assertTrue(r.err().contains("parameter TlsKeyStore") && r.err().contains("expired on"), r.err());
    }

    @Test
    void aDeniedOwnCertificateIsRefusedAtStart() throws Exception {
        Path host = copyHost("revoked");
        String serial = certs.labTls("revoked").certificate().getSerialNumber().toString(16);
        Files.writeString(host.resolve("denied-serials.txt"), serial + "  # revoked by the test\n");
        Run r = ModuleManagerCheckTest.run("-r", config("tls-denied", NETWORK_HOST, tls("revoked")).toString());
        assertEquals(ModuleManager.CONFIG_ERROR, r.status());
        assertTrue(r.err().contains("is on the deny list"), r.err());
    }

    @Test
    void aMalformedDenyListIsNamedWithItsLine() throws IOException {
        Path list = dir.resolve("bad-denied.txt");
        Files.writeString(list, "# fine\nab12\nnot-a-serial\n");
        Path f = config("tls-bad-list", NETWORK_HOST, "TlsKeyStore", "tls/server/keystore.p12", "TlsTrustStore",
                "tls/server/truststore.p12", "TlsPasswordFile", "tls/server/password", "TlsDeniedSerials", "bad-denied.txt");
        Run r = ModuleManagerCheckTest.run("-r", f.toString());
        assertEquals(ModuleManager.CONFIG_ERROR, r.status());
        assertTrue(r.err().contains("parameter TlsDeniedSerials: " + list + " line 3: 'not-a-serial' is not a certificate"
                + " serial number"), r.err());
    }

    @Test
    void tlsAndTheOptOutContradict() throws IOException {
        List<String> p = new ArrayList<>(List.of(tls("server")));
        p.add("PlainRmiOnNetwork");
        p.add("true");
        Run r = ModuleManagerCheckTest.run("-r", config("tls-and-plain", NETWORK_HOST, p.toArray(String[]::new)).toString());
        assertEquals(ModuleManager.CONFIG_ERROR, r.status());
        assertTrue(r.err().contains("parameter PlainRmiOnNetwork: is true, and the config names TLS settings"), r.err());
    }

    @Test
    void aRegistryOnANetworkAddressNeedsTlsOrTheOptOut() {
        Run r = ModuleManagerCheckTest.run("--registry", NETWORK_HOST + ":1");
        assertEquals(ModuleManager.USAGE, r.status());
        assertTrue(r.err().contains("not a loopback address") && r.err().contains("--tls <host folder>"), r.err());
    }
}
