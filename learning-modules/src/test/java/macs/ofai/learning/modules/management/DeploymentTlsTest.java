package macs.ofai.learning.modules.management;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

import javax.net.ssl.SSLContext;
import javax.net.ssl.SSLSocket;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

import macs.ofai.learning.modules.it.HostileTls;

/**
 * The deployment's TLS on a socket (DESIGN.md 9): a member with a certificate of the CA gets a
 * TLS 1.3 connection; a client without a certificate, with one of another CA, an expired, a
 * denied one or one naming another address, and a client that does not speak TLS, are each
 * refused before anything reaches the server's reader, and each refusal is logged with its reason;
 * a client refuses a server whose certificate names another host.
 */
class DeploymentTlsTest {

    private static TestCertificates certs;
    private static DeploymentTls server;
    private static DeploymentTls client;

    /** What the server logged (slf4j-simple writes to System.err, looked up at each line). */
    private final java.io.ByteArrayOutputStream logged = new java.io.ByteArrayOutputStream();
    private java.io.PrintStream originalErr;
    private ServerSocket listening;
    private final List<String> received = new CopyOnWriteArrayList<>();

    @BeforeAll
    static void certificates() throws Exception {
        certs = TestCertificates.get();
        server = certs.labTls("server");
        client = certs.labTls("client");
    }

    @BeforeEach
    void listen() throws IOException {
        originalErr = System.err;
        System.setErr(new java.io.PrintStream(new Tee(originalErr, logged), true,
                StandardCharsets.UTF_8));
        listening = server.listen(InetAddress.getLoopbackAddress(), 0, 50);
        Thread t = new Thread(() -> {
            while (!listening.isClosed()) {
                try (Socket s = listening.accept()) {
                    InputStream in = s.getInputStream();
                    byte[] b = new byte[4];
                    int n = in.readNBytes(b, 0, 4);
                    received.add(new String(b, 0, n, StandardCharsets.US_ASCII));
                    OutputStream out = s.getOutputStream();
                    out.write("pong".getBytes(StandardCharsets.US_ASCII));
                    out.flush();
                } catch (IOException e) {
                    // closed, or a client that went away
                }
            }
        }, "test server");
        t.setDaemon(true);
        t.start();
    }

    @AfterEach
    void close() throws IOException {
        listening.close();
        System.setErr(originalErr);
    }

    /** Writes to the console and to the captured log. */
    private static final class Tee extends OutputStream {
        private final OutputStream console;
        private final java.io.ByteArrayOutputStream captured;

        Tee(OutputStream console, java.io.ByteArrayOutputStream captured) {
            this.console = console;
            this.captured = captured;
        }

        @Override
        public void write(int b) throws IOException {
            console.write(b);
            synchronized (captured) {
                captured.write(b);
            }
        }

        @Override
        public void write(byte[] b, int off, int len) throws IOException {
            console.write(b, off, len);
            synchronized (captured) {
                captured.write(b, off, len);
            }
        }
    }

    private String log() {
        synchronized (logged) {
            return logged.toString(StandardCharsets.UTF_8);
        }
    }

    private int port() {
        return listening.getLocalPort();
    }

    /** Sends "ping" and returns the answer; a refused peer sees an exception or the end of the stream. */
    private static String ping(Socket s) throws IOException {
        s.setSoTimeout(10_000);
        s.getOutputStream().write("ping".getBytes(StandardCharsets.US_ASCII));
        s.getOutputStream().flush();
        byte[] b = s.getInputStream().readNBytes(4);
        return new String(b, StandardCharsets.US_ASCII);
    }

    private void awaitLog(String text) throws InterruptedException {
        long end = System.nanoTime() + Duration.ofSeconds(20).toNanos();
        while (System.nanoTime() < end) {
            if (log().contains(text)) {
                return;
            }
            Thread.sleep(20);
        }
        throw new AssertionError("no log line containing '" + text + "': " + log());
    }

    private static SSLContext context(Path keyHost, Path trustHost) throws Exception {
        return HostileTls.context(keyHost, trustHost);
    }

    private SSLSocket rawClient(SSLContext c) throws IOException {
        SSLSocket s = (SSLSocket) c.getSocketFactory().createSocket("127.0.0.1", port());
        s.setSoTimeout(10_000);
        return s;
    }

    @Test
    void aMemberTalksTls13() throws Exception {
        try (SSLSocket s = client.connect("127.0.0.1", port(), 5000)) {
            assertEquals("TLSv1.3", s.getSession().getProtocol());
            assertEquals("pong", ping(s));
            assertTrue(s.getSession().getPeerPrincipal().getName().contains("CN=server"));
        }
        assertEquals(List.of("ping"), received);
    }

    @Test
    void aClientWithoutCertificateIsRefusedAndLogged() throws Exception {
        try (SSLSocket s = rawClient(context(null, certs.labHost("client")))) {
            assertThrows(IOException.class, () -> refusedPing(s));
        }
        awaitLog("no client certificate");
        assertEquals(List.of(), received, "nothing reached the server's reader");
    }

    @Test
    void aCertificateOfAnotherCaIsRefusedAndLogged() throws Exception {
        try (SSLSocket s = rawClient(context(certs.other.hostFolder("intruder"), certs.labHost("client")))) {
            assertThrows(IOException.class, () -> refusedPing(s));
        }
        awaitLog("not one of the deployment's CA");
        assertEquals(List.of(), received);
    }

    @Test
    void anExpiredCertificateIsRefusedAndLogged() throws Exception {
        try (SSLSocket s = rawClient(context(certs.labHost("expired"), certs.labHost("client")))) {
            assertThrows(IOException.class, () -> refusedPing(s));
        }
        awaitLog("expired");
        assertEquals(List.of(), received);
    }

    @Test
    void aCertificateNamingAnotherAddressIsRefusedAndLogged() throws Exception {
        try (SSLSocket s = rawClient(context(certs.labHost("elsewhere"), certs.labHost("client")))) {
            assertThrows(IOException.class, () -> refusedPing(s));
        }
        awaitLog("not the peer's address 127.0.0.1");
        assertEquals(List.of(), received);
    }

    @Test
    void aPlainClientIsRefusedAndLogged() throws Exception {
        try (Socket s = new Socket("127.0.0.1", port())) {
            s.setSoTimeout(10_000);
            // the start of a JRMP (plain RMI) connection: magic "JRMI", version 2, stream protocol
            s.getOutputStream().write(new byte[] {'J', 'R', 'M', 'I', 0, 2, 0x4b});
            s.getOutputStream().flush();
            byte[] b = s.getInputStream().readNBytes(16);
            assertTrue(b.length == 0 || b[0] != 0x4e, "no JRMP ProtocolAck comes back");
        } catch (IOException expected) {
            // reset by the server: refused as well
        }
        awaitLog("not TLS");
        assertEquals(List.of(), received);
    }

    @Test
    void aDeniedCertificateIsRefusedAsSoonAsTheListChanges() throws Exception {
        // a server of its own, reading a deny list of its own that this test changes
        Path folder = Files.createTempDirectory(certs.root, "denying-server");
        for (String f : List.of(DeploymentCertificates.KEY_STORE, DeploymentCertificates.TRUST_STORE,
                DeploymentCertificates.PASSWORD)) {
            Files.copy(certs.labHost("server").resolve(f), folder.resolve(f));
        }
        Path denied = folder.resolve(DeploymentCertificates.DENIED_SERIALS);
        Files.writeString(denied, "# nothing denied yet\n");
        DeploymentTls denying = DeploymentTls.load(TlsSettings.fromFolder(folder));
        DeploymentTls revoked = certs.labTls("revoked");
        try (ServerSocket ss = denying.listen(InetAddress.getLoopbackAddress(), 0, 10)) {
            Thread t = new Thread(() -> {
                while (!ss.isClosed()) {
                    try (Socket s = ss.accept()) {
                        s.getInputStream().readNBytes(4);
                        s.getOutputStream().write("pong".getBytes(StandardCharsets.US_ASCII));
                    } catch (IOException e) {
                        // closed
                    }
                }
            });
            t.setDaemon(true);
            t.start();
            try (SSLSocket s = revoked.connect("127.0.0.1", ss.getLocalPort(), 5000)) {
                assertEquals("pong", ping(s), "not yet denied");
            }
            String serial = revoked.certificate().getSerialNumber().toString(16);
            Files.writeString(denied, "# revoked\n" + serial + "   # revoked\n");
            Files.setLastModifiedTime(denied, java.nio.file.attribute.FileTime.fromMillis(System.currentTimeMillis() + 2000));
            // a new connection: a resumed session is checked again too
            try (SSLSocket s = revoked.connect("127.0.0.1", ss.getLocalPort(), 5000)) {
                assertThrows(IOException.class, () -> refusedPing(s));
            }
            awaitLog("serial " + serial + " is on the deployment's deny list");
        }
    }

    @Test
    void aClientRefusesAServerWhoseCertificateNamesAnotherHost() throws Exception {
        DeploymentTls elsewhere = certs.labTls("elsewhere");
        try (ServerSocket ss = elsewhere.listen(InetAddress.getLoopbackAddress(), 0, 10)) {
            IOException e = assertThrows(IOException.class, () -> client.connect("127.0.0.1", ss.getLocalPort(), 5000)
                    .close());
            assertTrue(String.valueOf(e.getMessage()).contains("127.0.0.1") || String.valueOf(e.getMessage())
                    .contains("subject alternative"), e.toString());
        }
    }

    @Test
    void aSilentPeerDoesNotBlockOthers() throws Exception {
        try (Socket silent = new Socket("127.0.0.1", port())) {
            try (SSLSocket s = client.connect("127.0.0.1", port(), 5000)) {
                assertEquals("pong", ping(s));
            }
            assertTrue(silent.isConnected());
        }
    }

    /** Pings over a connection the server should refuse: throws, or returns what came (which must not be pong). */
    private static void refusedPing(Socket s) throws IOException {
        String answer = ping(s);
        if (!answer.equals("pong")) {
            throw new IOException("no answer: '" + answer + "'");
        }
    }
}
