package macs.ofai.learning.io.trajectory;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.atomic.AtomicInteger;

import com.sun.net.httpserver.HttpServer;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.io.StorageException;

/**
 * DOCTYPEs that declare entities or point elsewhere are refused: nothing expanded, nothing
 * fetched (a local HTTP server records any contact), no local file's content disclosed.
 */
class XmlSecurityTest {
    private static final String SECRET = "TOP-SECRET-CONTENT-4711";
    private final GenericTrajectoryXMLFileReader reader = new GenericTrajectoryXMLFileReader();
    private HttpServer server;
    private final AtomicInteger contacts = new AtomicInteger();
    private String base;

    @BeforeEach
    void startServer() throws Exception {
        server = HttpServer.create(new InetSocketAddress(InetAddress.getByName("127.0.0.1"), 0), 0);
        server.createContext("/", ex -> {
            contacts.incrementAndGet();
            byte[] body = ("<!ENTITY secret \"" + SECRET + "\">").getBytes(StandardCharsets.UTF_8);
            ex.sendResponseHeaders(200, body.length);
            ex.getResponseBody().write(body);
            ex.close();
        });
        server.start();
        base = "http://127.0.0.1:" + server.getAddress().getPort();
    }

    @AfterEach
    void stopServer() {
        server.stop(0);
    }

    private static String body(String idContent) {
        return "<GenericTrajectory>\n  <Id>" + idContent + "</Id>\n  <Type>java.lang.String</Type>\n"
                + "  <BeginOfActionApplication>0</BeginOfActionApplication>\n"
                + "  <EndOfActionApplication>0</EndOfActionApplication>\n  <DataSets>\n"
                + "    <Datum><Time>1</Time><Data>" + idContent + "</Data></Datum>\n  </DataSets>\n</GenericTrajectory>\n";
    }

    private StorageException refused(Path dir, String xml) throws Exception {
        Path file = dir.resolve("trajectory.xml");
        Files.writeString(file, xml);
        StorageException e = assertThrows(StorageException.class, () -> reader.readFile(file));
        assertEquals(file.toString(), e.getFile());
        assertTrue(e.getLine() > 0, e.getMessage());
        assertFalse(e.getMessage().contains(SECRET), e.getMessage());
        return e;
    }

    @Test
    void billionLaughsIsRefusedUnexpanded(@TempDir Path dir) throws Exception {
        StringBuilder dtd = new StringBuilder("<!DOCTYPE GenericTrajectory [\n  <!ENTITY lol \"lol\">\n");
        for (int i = 1; i <= 9; i++) {
            dtd.append("  <!ENTITY lol").append(i).append(" \"");
            for (int k = 0; k < 10; k++) {
                dtd.append("&lol").append(i == 1 ? "" : Integer.toString(i - 1)).append(';');
            }
            dtd.append("\">\n");
        }
        dtd.append("]>\n");
        long before = Runtime.getRuntime().totalMemory() - Runtime.getRuntime().freeMemory();
        StorageException e = refused(dir, "<?xml version=\"1.0\"?>\n" + dtd + body("&lol9;"));
        assertTrue(e.getMessage().contains("refused DOCTYPE"), e.getMessage());
        assertTrue(e.getLine() >= 2 && e.getLine() <= 13, "the line of the DOCTYPE: " + e.getMessage());
        long after = Runtime.getRuntime().totalMemory() - Runtime.getRuntime().freeMemory();
        assertTrue(after - before < 200_000_000L, "no expansion");
    }

    @Test
    void externalEntityToALocalFileIsRefusedAndNotRead(@TempDir Path dir) throws Exception {
        Path secret = dir.resolve("secret.txt");
        Files.writeString(secret, SECRET);
        StorageException e = refused(dir, "<?xml version=\"1.0\"?>\n<!DOCTYPE GenericTrajectory [\n"
                + "  <!ENTITY xxe SYSTEM \"" + secret.toUri() + "\">\n]>\n" + body("&xxe;"));
        assertTrue(e.getMessage().contains("refused DOCTYPE"), e.getMessage());
        // Also where the entity is merely referenced, without a DOCTYPE: an undeclared entity.
        e = refused(dir, "<?xml version=\"1.0\"?>\n" + body("&xxe;"));
        assertTrue(e.getMessage().contains("malformed XML") || e.getMessage().contains("entity"), e.getMessage());
    }

    @Test
    void remoteDtdIsRefusedAndNotFetched(@TempDir Path dir) throws Exception {
        StorageException e = refused(dir, "<?xml version=\"1.0\"?>\n<!DOCTYPE GenericTrajectory SYSTEM \""
                + base + "/GenericTrajectory.dtd\">\n" + body("&secret;"));
        assertTrue(e.getMessage().contains("is not a relative path"), e.getMessage());
        e = refused(dir, "<?xml version=\"1.0\"?>\n<!DOCTYPE GenericTrajectory PUBLIC \"-//X//Y\" \""
                + base + "/x.dtd\">\n" + body("&secret;"));
        assertTrue(e.getMessage().contains("refused DOCTYPE"), e.getMessage());
        e = refused(dir, "<?xml version=\"1.0\"?>\n<!DOCTYPE GenericTrajectory SYSTEM \"other.dtd\">\n" + body("x"));
        assertTrue(e.getMessage().contains("is not a relative path to GenericTrajectory.dtd"), e.getMessage());
        e = refused(dir, "<?xml version=\"1.0\"?>\n<!DOCTYPE GenericTrajectory SYSTEM \"GenericTrajectory.dtd\" [\n"
                + "  <!ENTITY % p SYSTEM \"" + base + "/p.dtd\"> %p;\n]>\n" + body("&secret;"));
        assertTrue(e.getMessage().contains("refused DOCTYPE"), e.getMessage());
        e = refused(dir, "<?xml version=\"1.0\"?>\n<!DOCTYPE Other SYSTEM \"GenericTrajectory.dtd\">\n" + body("x"));
        assertTrue(e.getMessage().contains("names root Other"), e.getMessage());
        assertEquals(0, contacts.get(), "the HTTP server was contacted");
        // The server works: a real client reaches it (so 0 above means nothing tried).
        try (var in = java.net.URI.create(base + "/probe").toURL().openStream()) {
            assertTrue(new String(in.readAllBytes(), StandardCharsets.UTF_8).contains(SECRET));
        }
        assertEquals(1, contacts.get());
    }

    @Test
    void ourOwnDoctypeWithARelativePathIsAccepted(@TempDir Path dir) throws Exception {
        Path file = dir.resolve("trajectory.xml");
        Files.writeString(file, "<?xml version=\"1.0\"?>\n<!DOCTYPE GenericTrajectory SYSTEM \"../../dtd/GenericTrajectory.dtd\">\n"
                + body("fine"));
        assertEquals("fine", reader.readFile(file).getID());
        Files.writeString(file, "<?xml version=\"1.0\"?>\n" + body("no doctype"));
        assertEquals("no doctype", reader.readFile(file).getID());
        assertEquals(0, contacts.get());
    }
}
