package macs.ofai.learning.modules.management;

import java.io.IOException;
import java.io.InterruptedIOException;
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
 * ({@link DeploymentTls#HANDSHAKE_TIMEOUT_MILLIS}) and in number ({@value #MAX_HANDSHAKES} at
 * once; more are closed at once), so that a peer that connects and sends nothing, or sends no TLS,
 * never holds up anyone else and never reaches the code that reads requests (RMI's or IIOP's).
 *
 * <p>Every refusal is logged at WARNING with the peer's address, the port and the reason: no client
 * certificate, a certificate of another CA, an expired or denied one, one that does not name the
 * peer, not TLS at all (plain RMI), a handshake that timed out.
 */
final class TlsServerSocket extends ServerSocket {

    /** Handshakes in progress at most. */
    static final int MAX_HANDSHAKES = 64;

    private static final Logger LOG = LoggerFactory.getLogger(TlsServerSocket.class);
    /** Put into the queue by close() so that a waiting accept() returns. */
    private static final Socket CLOSED = new Socket();

    private final DeploymentTls tls;
    private final BlockingQueue<Socket> authenticated = new LinkedBlockingQueue<>();
    private final Semaphore handshakes = new Semaphore(MAX_HANDSHAKES);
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
            if (!handshakes.tryAcquire()) {
                refused(raw.getRemoteSocketAddress(), MAX_HANDSHAKES + " handshakes are in progress already");
                closeQuietly(raw);
                continue;
            }
            Thread.ofVirtual().name("TLS handshake " + raw.getRemoteSocketAddress()).start(() -> {
                try {
                    handshake(raw);
                } finally {
                    handshakes.release();
                }
            });
        }
    }

    private void handshake(Socket raw) {
        SocketAddress peer = raw.getRemoteSocketAddress();
        try {
            raw.setSoTimeout(DeploymentTls.HANDSHAKE_TIMEOUT_MILLIS);
            raw.setTcpNoDelay(true); // see DeploymentTls.connect
            SSLSocket s = tls.serverSide(raw);
            s.startHandshake();
            tls.recheck(s.getSession());
            raw.setSoTimeout(0);
            if (closing) {
                closeQuietly(s);
                return;
            }
            authenticated.add(s);
            if (closing && authenticated.remove(s)) {
                closeQuietly(s); // close() ran meanwhile: no accept() will take it
            }
        } catch (IOException | java.security.cert.CertificateException | RuntimeException e) {
            refused(peer, reason(e));
            closeQuietly(raw);
        }
    }

    private void refused(SocketAddress peer, String reason) {
        LOG.warn("TLS refused a connection from " + peer + " to port " + getLocalPort()
                + ": " + reason);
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
