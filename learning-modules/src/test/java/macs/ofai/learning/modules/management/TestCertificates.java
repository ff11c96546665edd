package macs.ofai.learning.modules.management;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.List;

/**
 * Certificates for the TLS tests, made once per JVM with {@link DeploymentCertificates} (keytool
 * is slow to start): deployment "lab" with hosts {@code server} and {@code client} (127.0.0.1),
 * {@code elsewhere} (naming only 10.255.0.9), {@code expired} (127.0.0.1, ended nine days ago) and
 * {@code revoked} (127.0.0.1, not yet on the deny list: tests revoke it); deployment "other" (its
 * own CA) with host {@code intruder} (127.0.0.1).
 */
public final class TestCertificates {

    private static TestCertificates made;

    public final Path root;
    public final DeploymentCertificates lab;
    public final DeploymentCertificates other;

    private TestCertificates(Path root) throws CertificatesException {
        this.root = root;
        lab = new DeploymentCertificates(root.resolve("lab"));
        other = new DeploymentCertificates(root.resolve("other"));
        lab.createCa("lab", DeploymentCertificates.CA_DAYS, false);
        lab.createHost("server", List.of("127.0.0.1", "localhost"), DeploymentCertificates.HOST_DAYS, null, false);
        lab.createHost("client", List.of("127.0.0.1"), DeploymentCertificates.HOST_DAYS, null, false);
        lab.createHost("elsewhere", List.of("10.255.0.9"), DeploymentCertificates.HOST_DAYS, null, false);
        lab.createHost("expired", List.of("127.0.0.1"), 1, "-10d", false);
        lab.createHost("revoked", List.of("127.0.0.1"), DeploymentCertificates.HOST_DAYS, null, false);
        other.createCa("other", DeploymentCertificates.CA_DAYS, false);
        other.createHost("intruder", List.of("127.0.0.1"), DeploymentCertificates.HOST_DAYS, null, false);
    }

    /** The certificates (made on first use, removed when the JVM ends). */
    public static synchronized TestCertificates get() throws IOException, CertificatesException {
        if (made == null) {
            Path root = Files.createTempDirectory("macs-tls-test-");
            Runtime.getRuntime().addShutdownHook(new Thread(() -> delete(root)));
            made = new TestCertificates(root);
        }
        return made;
    }

    /** The host folder of {@code host} in deployment "lab". */
    public Path labHost(String host) {
        return lab.hostFolder(host);
    }

    /** Loads a lab host's TLS. */
    public DeploymentTls labTls(String host) throws TlsSetupException {
        return DeploymentTls.load(TlsSettings.fromFolder(labHost(host)));
    }

    private static void delete(Path root) {
        try (var walk = Files.walk(root)) {
            for (Path p : walk.sorted(Comparator.reverseOrder()).toList()) {
                Files.deleteIfExists(p);
            }
        } catch (IOException e) {
            // a temporary folder: the system cleans it up in the end
        }
    }
}
