package macs.ofai.learning.modules.management;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.util.List;
import java.util.OptionalInt;
import java.util.concurrent.CopyOnWriteArrayList;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.slf4j.Marker;
import org.slf4j.event.Level;
import org.slf4j.helpers.LegacyAbstractLogger;
import org.slf4j.helpers.MessageFormatter;

/** The refusal log's rate limit and its end with its server socket; the peer's uid from the kernel's table. */
class RefusalLogTest {

    /** A logger that keeps its lines. */
    static final class Lines extends LegacyAbstractLogger {
        private static final long serialVersionUID = 1L;
        final List<String> lines = new CopyOnWriteArrayList<>();

        @Override
        protected String getFullyQualifiedCallerName() {
            return null;
        }

        @Override
        protected void handleNormalizedLoggingCall(Level level, Marker marker, String msg, Object[] args, Throwable t) {
            lines.add(MessageFormatter.basicArrayFormat(msg, args));
        }

        @Override
        public boolean isTraceEnabled() {
            return true;
        }

        @Override
        public boolean isDebugEnabled() {
            return true;
        }

        @Override
        public boolean isInfoEnabled() {
            return true;
        }

        @Override
        public boolean isWarnEnabled() {
            return true;
        }

        @Override
        public boolean isErrorEnabled() {
            return true;
        }
    }

    @Test
    void oneLineAnIntervalAndTheCountLoggedWhenClosed() throws Exception {
        Lines log = new Lines();
        RefusalLog r = new RefusalLog(log);
        InetAddress peer = InetAddress.getByName("192.0.2.7");
        for (int i = 0; i < 40; i++) {
            int n = i;
            r.refused(peer, "no certificate", () -> "refused #" + n);
        }
        r.refused(InetAddress.getByName("192.0.2.8"), "no certificate", () -> "other peer");
        assertEquals(List.of("refused #0", "other peer"), log.lines);
        assertTrue(r.flushing());
        r.close();
        assertFalse(r.flushing(), "the periodic flush runs on after close");
        assertEquals(3, log.lines.size(), log.lines.toString());
        assertTrue(log.lines.get(2).startsWith("refused #39 (and 38 more such refusals from 192.0.2.7"), log.lines.get(2));
        r.close(); // twice: nothing more
        assertEquals(3, log.lines.size());
    }

    @Test
    void theSameUserSocketsFlushEndsWhenItCloses() throws Exception {
        Assumptions.assumeTrue(LocalPeers.ownUid().isPresent(), "no /proc: the same-user check is off (not Linux)");
        try (ServerSocket server = LocalPeers.sameUser(InetAddress.getLoopbackAddress(), 0, 8)) {
            try (Socket client = new Socket(InetAddress.getLoopbackAddress(), server.getLocalPort());
                    Socket accepted = server.accept()) {
                // this process holds both ends: the kernel's table names our uid for the peer
                OptionalInt peer = LocalPeers.peerUid(accepted);
                assertEquals(LocalPeers.ownUid(), peer);
                assertEquals(client.getLocalPort(), accepted.getPort());
            }
            RefusalLog r = refusals(server);
            assertTrue(r.flushing());
            server.close();
            assertFalse(r.flushing(), "the refusal log of a closed server socket still flushes");
        }
    }

    private static RefusalLog refusals(ServerSocket s) throws IOException {
        try {
            var f = s.getClass().getDeclaredField("refusals");
            f.setAccessible(true);
            return (RefusalLog) f.get(s);
        } catch (ReflectiveOperationException e) {
            throw new IOException(e);
        }
    }
}
