package macs.ofai.learning.modules.management;

import java.io.IOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.OptionalInt;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Loopback is not a trust boundary on a shared machine (DESIGN.md section 9): every user of the
 * host can connect to 127.0.0.1. A module serving plain RMI on loopback therefore serves only
 * connections from processes of its own user: on accepting one it looks up the peer's socket in
 * the kernel's table ({@code /proc/net/tcp} and {@code tcp6}, the "uid" column: the owner of the
 * socket at the other end) and closes the connection where another user holds it — before
 * anything is read, so that another user can neither list nor use the registry, add, read, or
 * rebind a module's name. No setup is needed; where the table cannot be read (not Linux) nothing
 * is checked, and that is said once at start.
 */
public final class LocalPeers {
    private static final Logger LOG = LoggerFactory.getLogger(LocalPeers.class);
    private static final List<Path> TABLES = List.of(Path.of("/proc/net/tcp"), Path.of("/proc/net/tcp6"));
    private static volatile boolean warned;

    private LocalPeers() {
    }

    /** The effective uid of this process, or empty where the system does not say (not Linux). */
    static OptionalInt ownUid() {
        try {
            return OptionalInt.of((Integer) Files.getAttribute(Path.of("/proc/self"), "unix:uid"));
        } catch (IOException | UnsupportedOperationException | IllegalArgumentException e) {
            return OptionalInt.empty();
        }
    }

    /**
     * The uid owning the other end of the loopback connection {@code s} (accepted here), or empty
     * where the kernel's table cannot be read; -1 where it holds no such socket (the peer is gone).
     */
    static OptionalInt peerUid(Socket s) {
        int peerPort = s.getPort();
        int ourPort = s.getLocalPort();
        boolean readable = false;
        // an IPv4 peer is in tcp, unless the server socket is a dual-stack one (then tcp6 holds it as
        // ::ffff:127.x): the likelier table first, the other only where the first has no such socket
        List<Path> order = s.getInetAddress() instanceof java.net.Inet6Address ? TABLES.reversed() : TABLES;
        for (Path table : order) {
            // read up to the peer's line only: the table grows with the machine's sockets
            try (java.io.BufferedReader r = Files.newBufferedReader(table)) {
                readable = true;
                r.readLine(); // the header
                for (String line = r.readLine(); line != null; line = r.readLine()) {
                    String[] f = line.trim().split("\\s+");
                    if (f.length < 8) {
                        continue;
                    }
                    // the peer's socket: local = its port, remote = ours
                    if (port(f[1]) == peerPort && port(f[2]) == ourPort && loopback(f[1])) {
                        try {
                            return OptionalInt.of(Integer.parseInt(f[7]));
                        } catch (NumberFormatException e) {
                            // a malformed line: go on
                        }
                    }
                }
            } catch (IOException e) {
                // this table cannot be read: the other may
            }
        }
        return readable ? OptionalInt.of(-1) : OptionalInt.empty();
    }

    private static int port(String hexAddress) {
        int colon = hexAddress.lastIndexOf(':');
        try {
            return Integer.parseInt(hexAddress.substring(colon + 1), 16);
        } catch (NumberFormatException | StringIndexOutOfBoundsException e) {
            return -1;
        }
    }

    /** Whether the table's address (hex, the kernel's byte order) is a loopback one (127/8, ::1, ::ffff:127/104). */
    private static boolean loopback(String hexAddress) {
        String a = hexAddress.substring(0, hexAddress.lastIndexOf(':'));
        if (a.length() == 8) {
            return a.endsWith("7F"); // 127.x.y.z, stored little-endian
        }
        return a.equals("00000000000000000000000001000000") || (a.startsWith("0000000000000000FFFF0000") && a.endsWith("7F"));
    }

    /** A server socket on {@code bind} that hands out only connections of this process's user (see the class comment). */
    public static ServerSocket sameUser(InetAddress bind, int port, int backlog) throws IOException {
        OptionalInt own = ownUid();
        if (own.isEmpty()) {
            if (!warned) {
                warned = true;
                LOG.warn("plain RMI on loopback: this system does not say which user holds a connection (no"
                        + " /proc): other users of this machine can connect; use the deployment's TLS where they must not");
            }
            ServerSocket s = new ServerSocket();
            s.setReuseAddress(true);
            s.bind(new InetSocketAddress(bind, port), backlog);
            return s;
        }
        return new SameUser(bind, port, backlog, own.getAsInt());
    }

    private static final class SameUser extends ServerSocket {
        private final int uid;
        private final RefusalLog refusals = new RefusalLog(LOG);

        SameUser(InetAddress bind, int port, int backlog, int uid) throws IOException {
            this.uid = uid;
            setReuseAddress(true);
            bind(new InetSocketAddress(bind, port), backlog);
        }

        @Override
        public Socket accept() throws IOException {
            while (true) {
                Socket s = super.accept();
                OptionalInt peer = s.getInetAddress().isLoopbackAddress() ? peerUid(s) : OptionalInt.of(uid);
                if (peer.isEmpty() || peer.getAsInt() == uid) {
                    return s;
                }
                int other = peer.getAsInt();
                refusals.refused(s.getInetAddress(),
                        "uid " + other, () -> "refused a connection from " + s.getRemoteSocketAddress() + " to port "
                                + getLocalPort() + ": " + (other < 0 ? "its socket is not in the kernel's table"
                                : "it belongs to uid " + other + ", not to this module's user (uid " + uid + ")")
                                + "; plain RMI on loopback serves its own user only");
                try {
                    s.close();
                } catch (IOException e) {
                    // closing a refused connection: nothing to do about a failure
                }
            }
        }

        @Override
        public void close() throws IOException {
            try {
                super.close();
            } finally {
                refusals.close();
            }
        }
    }
}
