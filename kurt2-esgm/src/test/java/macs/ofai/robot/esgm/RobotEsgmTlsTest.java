package macs.ofai.robot.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.net.URI;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.security.KeyStore;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import javax.net.ssl.SSLContext;
import javax.net.ssl.SSLSocket;
import javax.net.ssl.TrustManagerFactory;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.esgm.simulator.EsgmSimulator;
import macs.ofai.learning.modules.management.DeploymentCertificates;

/**
 * The robot's ESGM speaks TLS across hosts (issue 28, item 3): {@code Kurt2Robot --host} on an
 * address that is not loopback refuses to serve plain IIOP (it served every sensor stream to
 * anyone); with {@code --tls} it serves {@code corbaloc:ssliop:...} to a member and refuses a
 * stranger, with or without TLS of its own. Each party is a JVM of its own.
 */
class RobotEsgmTlsTest {

    @TempDir
    Path dir;

    private static final Path WORLD = Kurt2RecordTest.WORLD;

    private static List<String> java(String main, String... args) {
        List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "--enable-native-access=ALL-UNNAMED", "-cp", System.getProperty("java.class.path"), main));
        cmd.addAll(List.of(args));
        return cmd;
    }

    private static String run(List<String> cmd) throws Exception {
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(120, TimeUnit.SECONDS), out);
        return out;
    }

    @Test
    void plainIiopOnANetworkAddressIsRefused() throws Exception {
        Process p = new ProcessBuilder(java(Kurt2Robot.class.getName(), "--world", WORLD.toString(), "--host",
                "10.255.0.9", "--drives", "1")).redirectErrorStream(true).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertTrue(p.waitFor(60, TimeUnit.SECONDS), out);
        assertEquals(2, p.exitValue(), out);
        assertTrue(out.contains("not a loopback address") && out.contains("--tls"), out);
        // and the server itself, as a library would call it
        IllegalStateException e = assertThrows(IllegalStateException.class, () -> RobotEsgmServer.start(null,
                "10.255.0.9", 0, EsgmSimulator.Transport.PLAIN));
        assertTrue(e.getMessage().contains("plain IIOP to anyone"), e.getMessage());
    }

    @Test
    void overTlsAMemberReadsAndStrangersAreRefused() throws Exception {
        DeploymentCertificates certs = new DeploymentCertificates(dir.resolve("certs/lab"));
        certs.createCa("lab", DeploymentCertificates.CA_DAYS, false);
        certs.createHost("robot", List.of("127.0.0.1"), DeploymentCertificates.HOST_DAYS, null, false);
        certs.createHost("learner", List.of("127.0.0.1"), DeploymentCertificates.HOST_DAYS, null, false);
        Process robot = new ProcessBuilder(java(Kurt2Robot.class.getName(), "--world", WORLD.toString(), "--host",
                "127.0.0.1", "--port", "0", "--speed", "0", "--drives", "2", "--tls", certs.hostFolder("robot").toString()))
                .redirectErrorStream(true).start();
        try {
            BufferedReader r = new BufferedReader(new InputStreamReader(robot.getInputStream(), StandardCharsets.UTF_8));
            String url = null;
            StringBuilder seen = new StringBuilder();
            for (String line; url == null && (line = r.readLine()) != null; ) {
                seen.append(line).append('\n');
                if (line.startsWith("ESGM ")) {
                    url = line.substring(5).strip();
                }
            }
            assertTrue(url != null && url.startsWith("corbaloc:ssliop:1.2@127.0.0.1:"), seen.toString());
            Thread t = new Thread(() -> r.lines().forEach(l -> { }));
            t.setDaemon(true);
            t.start();

            String member = run(java(EsgmTlsProbe.class.getName(), "member", certs.hostFolder("learner").toString(), url));
            assertTrue(member.contains("streams: ") && !member.contains("streams: 0"), member);
            String stranger = run(java(EsgmTlsProbe.class.getName(), "stranger", url));
            assertTrue(stranger.contains("refused: "), stranger);
            assertTrue(!stranger.contains("streams: "), stranger);

            // a stranger with TLS but no certificate of the deployment: the handshake is refused
            Matcher m = Pattern.compile(":(\\d+)/ESGM").matcher(url);
            assertTrue(m.find(), url);
            KeyStore trust = KeyStore.getInstance("PKCS12");
            trust.load(null, null);
            trust.setCertificateEntry("ca", java.security.cert.CertificateFactory.getInstance("X.509").generateCertificate(
                    java.nio.file.Files.newInputStream(certs.caCertificate())));
            TrustManagerFactory tmf = TrustManagerFactory.getInstance("PKIX");
            tmf.init(trust);
            SSLContext ctx = SSLContext.getInstance("TLSv1.3");
            ctx.init(null, tmf.getTrustManagers(), null);
            try (SSLSocket s = (SSLSocket) ctx.getSocketFactory().createSocket("127.0.0.1", Integer.parseInt(m.group(1)))) {
                s.setSoTimeout(10_000);
                s.startHandshake();
                // TLS 1.3: the server's refusal of the missing certificate arrives with the first read
                int got = s.getInputStream().read();
                assertEquals(-1, got, "the robot's ESGM served a client without a certificate");
            } catch (java.io.IOException refused) {
                // refused: as it must be
            }
            System.out.println("RobotEsgmTlsTest: " + url + " served a member (" + member.strip() + "), refused a plain"
                    + " stranger (" + stranger.strip().lines().reduce((a, b) -> b).orElse("") + ") and one without a"
                    + " certificate");
        } finally {
            robot.destroy();
            robot.waitFor(20, TimeUnit.SECONDS);
            robot.destroyForcibly();
        }
    }
}
