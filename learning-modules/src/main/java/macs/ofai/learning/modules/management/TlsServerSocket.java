package macs.ofai.learning.modules.management;

import java.io.IOException;
import java.io.InterruptedIOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.net.SocketAddress;
import java.net.SocketException;
import java.net.SocketTimeoutException;
import java.security.cert.CertPathValidatorException;
import java.security.cert.CertificateExpiredException;
import java.security.cert.CertificateNotYetValidException;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.Semaphore;
import java.util.concurrent.TimeUnit;

import javax.net.ssl.SSLHandshakeException;
import javax.net.ssl.SSLSocket;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * A listening socket whose {@link #accept()} hands out only connections whose peer completed the
 * TLS handshake with a certificate of the deployment (DESIGN.md section 9). A thread of its own
 * accepts the TCP connections; each handshake runs on a virtual thread of its own, bounded in time
 * ({@link DeploymentTls#HANDSHAKE_TIMEOUT_MILLIS} from the accept) and in number: at most
 * {@value #MAX_HANDSHAKES} at once, of which at most {@value #MAX_HANDSHAKES_PER_PEER} from one peer
 * address; a peer's further connections wait for a slot of their own address (at most
 * {@value #MAX_WAITING_PER_PEER} wait; more are closed at once), within the same deadline. So a
 * peer that connects and sends nothing, or sends no TLS, never holds up anyone else and never
 * reaches the code that reads requests (RMI's or IIOP's): a stranger with any number of idle
 * connections holds {@value #MAX_HANDSHAKES_PER_PEER} slots, the members keep the rest, and a
 * member host whose modules all connect at once waits its turn rather than being refused. An
 * authenticated peer may hold {@value #MAX_CONNECTIONS_PER_PEER} connections at once, all peers
 * together {@value #MAX_CONNECTIONS}.
 *
 * <p>Every refusal is logged at WARNING with the peer's address, the port and the reason: no client
 * certificate, a certificate of another CA, an expired or denied one, one that does not name the
 * peer, not TLS at all (plain RMI), a handshake that timed out, too many at once — at most one
 * line per peer and kind of refusal every {@value RefusalLog#INTERVAL_MILLIS} ms, with the count
 * of the others ({@link RefusalLog}).
 */
final class TlsServerSocket extends ServerSocket {

    /** Handshakes in progress at most. */
    static final int MAX_HANDSHAKES = 64;
    /** Handshakes in progress from one peer address at most. */
    static final int MAX_HANDSHAKES_PER_PEER = 8;
    /** Connections of one peer address waiting for a handshake slot at most. */
    static final int MAX_WAITING_PER_PEER = 64;
    /** Authenticated connections of one peer address open at once at most. */
    static final int MAX_CONNECTIONS_PER_PEER = 256;
    /** Authenticated connections open at once at most, of all peers. */
    static final int MAX_CONNECTIONS = 1024;

    private static final Logger LOG = LoggerFactory.getLogger(TlsServerSocket.class);
    /** Put into the queue by close() so that a waiting accept() returns. */
    private static final Socket CLOSED = new Socket();

    private final DeploymentTls tls;
    private final BlockingQueue<Socket> authenticated = new LinkedBlockingQueue<>();
    private final Semaphore handshakes = new Semaphore(MAX_HANDSHAKES);
    /** Per peer address: handshakes in progress, authenticated connections open. */
    private final java.util.concurrent.ConcurrentHashMap<InetAddress, Peer> perPeer = new java.util.concurrent.ConcurrentHashMap<>();
    private final RefusalLog refusals = new RefusalLog(LOG);
    /** The authenticated connections open, of all peers (as counted at the last look of each peer). */
    private final java.util.concurrent.atomic.AtomicInteger openConnections = new java.util.concurrent.atomic.AtomicInteger();
    private volatile boolean closing;

    TlsServerSocket(DeploymentTls tls, InetSocketAddress bind, int backlog) throws IOException {
        this.tls = tls;
        setReuseAddress(true);
        bind(bind, backlog);
        Thread t = new Thread(this::acceptLoop, "TLS accept " + getLocalSocketAddress());
        t.setDaemon(true);
        t.start();
    }

    private Socket acceptTcp() throws IOException {
        return super.accept();
    }

    private void acceptLoop() {
        while (!closing) {
            Socket raw;
            try {
                raw = acceptTcp();
            } catch (IOException e) {
                if (closing || isClosed()) {
                    return;
                }
                LOG.warn("TLS port " + getLocalPort() + ": accept failed: " + e);
                pause();
                continue;
            }
            InetAddress peer = raw.getInetAddress();
            long deadline = System.nanoTime() + DeploymentTls.HANDSHAKE_TIMEOUT_MILLIS * 1_000_000L;
            Peer slot;
            try {
                slot = admit(peer);
            } catch (Refused r) {
                refused(raw.getRemoteSocketAddress(), r.getMessage());
                closeQuietly(raw);
                continue;
            }
            Thread.ofVirtual().name("TLS handshake " + raw.getRemoteSocketAddress()).start(() -> {
                Socket opened = null;
                try {
                    opened = handshakeInTurn(raw, slot, deadline);
                } finally {
                    leave(peer, opened);
                }
            });
        }
    }

    /** One peer address: its handshake slots, its connections waiting or in a handshake, its authenticated ones. */
    private final class Peer {
        final Semaphore slots = new Semaphore(MAX_HANDSHAKES_PER_PEER);
        int pending;
        final List<Socket> open = new ArrayList<>();

        /** Its open connections, the closed ones forgotten (called inside the map's compute for its key). */
        int openConnections() {
            int before = open.size();
            open.removeIf(Socket::isClosed);
            openConnections.addAndGet(open.size() - before);
            return open.size();
        }

        void opened(Socket s) {
            open.add(s);
            openConnections.incrementAndGet();
        }
    }

    private volatile long lastSweep = System.nanoTime();

    /** Every few seconds: forgets the closed connections of every peer, and the peers with none. */
    private void sweep() {
        long now = System.nanoTime();
        if (now - lastSweep < 5_000_000_000L) {
            return;
        }
        lastSweep = now;
        for (InetAddress a : new ArrayList<>(perPeer.keySet())) {
            perPeer.computeIfPresent(a, (k, n) -> n.openConnections() == 0 && n.pending <= 0 ? null : n);
        }
    }

    /** Why a connection is refused before its handshake. */
    private static final class Refused extends Exception {
        Refused(String why) {
            super(why, null, false, false);
        }
    }

    /**
     * Counts a connection of {@code peer} in and returns its address's slots, or refuses it: too
     * many of the address wait already, or it has {@value #MAX_CONNECTIONS_PER_PEER} open.
     */
    private Peer admit(InetAddress peer) throws Refused {
        sweep();
        String[] why = new String[1];
        Peer p = perPeer.compute(peer, (k, c) -> {
            Peer n = c == null ? new Peer() : c;
            if (n.pending >= MAX_HANDSHAKES_PER_PEER + MAX_WAITING_PER_PEER) {
                why[0] = n.pending + " connections from this address wait for their handshake already";
            } else if (n.openConnections() >= MAX_CONNECTIONS_PER_PEER) {
                why[0] = MAX_CONNECTIONS_PER_PEER + " connections from this address are open already";
            } else if (openConnections.get() >= MAX_CONNECTIONS) {
                why[0] = MAX_CONNECTIONS + " connections are open already";
            } else {
                n.pending++;
            }
            return n;
        });
        if (why[0] != null) {
            perPeer.computeIfPresent(peer, (k, n) -> n.pending <= 0 && n.openConnections() == 0 ? null : n);
            throw new Refused(why[0]);
        }
        return p;
    }

    /** A connection of {@code peer} is through its handshake, with the authenticated {@code opened} or none (null). */
    private void leave(InetAddress peer, Socket opened) {
        perPeer.computeIfPresent(peer, (k, n) -> {
            n.pending--;
            if (opened != null) {
                n.opened(opened);
            }
            return n.pending <= 0 && n.openConnections() == 0 ? null : n;
        });
    }

    /** Waits for a slot of the peer's address and one of all, then runs the handshake; by {@code deadline}. */
    private Socket handshakeInTurn(Socket raw, Peer peer, long deadline) {
        try {
            if (!peer.slots.tryAcquire(remaining(deadline), TimeUnit.NANOSECONDS)) {
                refused(raw.getRemoteSocketAddress(), "no handshake slot within " + DeploymentTls.HANDSHAKE_TIMEOUT_MILLIS
                        + " ms: " + MAX_HANDSHAKES_PER_PEER + " handshakes from this address were in progress");
                closeQuietly(raw);
                return null;
            }
            try {
                if (!handshakes.tryAcquire(remaining(deadline), TimeUnit.NANOSECONDS)) {
                    refused(raw.getRemoteSocketAddress(), "no handshake slot within " + DeploymentTls.HANDSHAKE_TIMEOUT_MILLIS
                            + " ms: " + MAX_HANDSHAKES + " handshakes were in progress");
                    closeQuietly(raw);
                    return null;
                }
                try {
                    return handshake(raw, deadline);
                } finally {
                    handshakes.release();
                }
            } finally {
                peer.slots.release();
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            closeQuietly(raw);
            return null;
        }
    }

    private static long remaining(long deadline) {
        return Math.max(0, deadline - System.nanoTime());
    }

    /** The handshake; returns the authenticated socket (handed to accept()), or null where it was refused. */
    private Socket handshake(Socket raw, long deadline) {
        SocketAddress peer = raw.getRemoteSocketAddress();
        try {
            raw.setSoTimeout((int) Math.max(1000, remaining(deadline) / 1_000_000L));
            raw.setTcpNoDelay(true); // see DeploymentTls.connect
            SSLSocket s = tls.serverSide(raw);
            s.startHandshake();
            tls.recheck(s.getSession());
            raw.setSoTimeout(0);
            if (closing) {
                closeQuietly(s);
                return null;
            }
            authenticated.add(s);
            if (closing && authenticated.remove(s)) {
                closeQuietly(s); // close() ran meanwhile: no accept() will take it
                return null;
            }
            return s;
        } catch (IOException | java.security.cert.CertificateException | RuntimeException e) {
            refused(peer, reason(e));
            closeQuietly(raw);
            return null;
        }
    }

    private void refused(SocketAddress peer, String reason) {
        InetAddress address = peer instanceof InetSocketAddress a ? a.getAddress() : null;
        java.util.function.Supplier<String> line = () -> "TLS refused a connection from " + peer + " to port "
                + getLocalPort() + ": " + reason;
        if (address == null) {
            LOG.warn(line.get());
        } else {
            // the kind: the reason up to its details ("no client certificate", "the certificate expired")
            int cut = reason.indexOf('(');
            String kind = (cut > 0 ? reason.substring(0, cut) : reason).replaceAll("\\d+", "#");
            refusals.refused(address, kind.length() > 60 ? kind.substring(0, 60) : kind, line);
        }
    }

    /** The reason of a failed handshake in words, with the JDK's own message. */
    static String reason(Throwable e) {
        String all = describe(e);
        // the precise cause first: the JDK wraps it in path-validation and handshake exceptions
        for (Throwable c = e; c != null; c = c.getCause()) {
            if (c instanceof DeploymentTrustManager.DeniedCertificateException
                    || c instanceof DeploymentTrustManager.WrongPeerException) {
                return c.getMessage();
            }
            if (c instanceof CertificateExpiredException) {
                return "the certificate expired (" + all + ")";
            }
            if (c instanceof CertificateNotYetValidException) {
                return "the certificate is not valid yet (" + all + ")";
            }
            if (c instanceof SocketTimeoutException) {
                return "no handshake within " + DeploymentTls.HANDSHAKE_TIMEOUT_MILLIS + " ms (" + all + ")";
            }
            if (c instanceof javax.net.ssl.SSLPeerUnverifiedException) {
                return "no client certificate (" + all + ")";
            }
        }
        for (Throwable c = e; c != null; c = c.getCause()) {
            if (c instanceof CertPathValidatorException) {
                return "the certificate is not one of the deployment's CA (" + all + ")";
            }
        }
        String m = String.valueOf(e.getMessage());
        if (e instanceof SSLHandshakeException && m.contains("Empty client certificate chain")) {
            return "no client certificate (" + all + ")";
        }
        if (m.contains("Unsupported or unrecognized SSL message") || m.contains("plaintext connection")) {
            return "not TLS: plain RMI or another protocol (" + all + ")";
        }
        if (m.contains("PKIX path") || m.contains("unable to find valid certification path")) {
            return "the certificate is not one of the deployment's CA (" + all + ")";
        }
        return all;
    }

    private static String describe(Throwable e) {
        StringBuilder b = new StringBuilder();
        for (Throwable c = e; c != null; c = c.getCause()) {
            if (b.length() > 0) {
                b.append(" <- ");
            }
            b.append(c.getClass().getSimpleName()).append(": ").append(c.getMessage());
        }
        return b.toString();
    }

    @Override
    public Socket accept() throws IOException {
        if (closing || isClosed()) {
            throw new SocketException("Socket is closed");
        }
        int timeout = getSoTimeout();
        Socket s;
        try {
            s = timeout > 0 ? authenticated.poll(timeout, TimeUnit.MILLISECONDS) : authenticated.take();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new InterruptedIOException("interrupted while waiting for a TLS connection");
        }
        if (s == null) {
            throw new SocketTimeoutException("no authenticated connection within " + timeout + " ms");
        }
        if (s == CLOSED) {
            authenticated.add(CLOSED);
            throw new SocketException("Socket is closed");
        }
        return s;
    }

    @Override
    public void close() throws IOException {
        closing = true;
        try {
            super.close();
        } finally {
            List<Socket> pending = new ArrayList<>();
            authenticated.drainTo(pending);
            for (Socket s : pending) {
                if (s != CLOSED) {
                    closeQuietly(s);
                }
            }
            authenticated.add(CLOSED);
            refusals.close();
        }
    }

    private static void pause() {
        try {
            Thread.sleep(100);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private static void closeQuietly(Socket s) {
        try {
            s.close();
        } catch (IOException e) {
            // closing a refused connection: nothing to do about a failure
        }
    }
}
