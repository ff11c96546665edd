package macs.ofai.learning.modules.management;

import java.io.IOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.security.GeneralSecurityException;
import java.security.KeyStore;
import java.security.KeyStoreException;
import java.security.UnrecoverableKeyException;
import java.security.cert.CertPathValidator;
import java.security.cert.CertPathValidatorException;
import java.security.cert.Certificate;
import java.security.cert.CertificateExpiredException;
import java.security.cert.CertificateFactory;
import java.security.cert.CertificateNotYetValidException;
import java.security.cert.PKIXParameters;
import java.security.cert.TrustAnchor;
import java.security.cert.X509Certificate;
import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.HashSet;
import java.util.List;
import java.util.Optional;
import java.util.Set;

import javax.net.ssl.KeyManagerFactory;
import javax.net.ssl.SSLContext;
import javax.net.ssl.SSLParameters;
import javax.net.ssl.SSLPeerUnverifiedException;
import javax.net.ssl.SSLSession;
import javax.net.ssl.SSLSocket;
import javax.net.ssl.TrustManager;
import javax.net.ssl.TrustManagerFactory;
import javax.net.ssl.X509ExtendedTrustManager;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import macs.ofai.tools.ModuleParameters;

/**
 * One host's TLS for the deployment it belongs to (DESIGN.md section 9, security model): TLS 1.3
 * only, the server requiring a client certificate, every peer checked by the {@link
 * DeploymentTrustManager} (issued by the deployment's CA, valid, not denied, naming the peer's
 * address), the client also checking the server's certificate against the host it dialled.
 *
 * <p>Loaded from {@link TlsSettings} ({@link #load}); a JVM that talks TLS {@linkplain #install
 * installs} one, which the RMI socket factories ({@link TlsRmiClientSocketFactory}, {@link
 * TlsRmiServerSocketFactory}) and the ESGM bridge's IIOP socket factories use. Server sockets
 * authenticate each connection before anyone reads from it ({@link TlsServerSocket}) and log every
 * refusal with the peer's address and the reason.
 */
public final class DeploymentTls {

    /** The only protocol spoken. */
    public static final String PROTOCOL = "TLSv1.3";
    /** How long a TCP connect may take. */
    public static final int CONNECT_TIMEOUT_MILLIS = 10_000;
    /** How long a TLS handshake may take, on either side. */
    public static final int HANDSHAKE_TIMEOUT_MILLIS = 10_000;
    /** How long a server keeps a session for resumption (a resumed peer is checked again). */
    private static final int SESSION_TIMEOUT_SECONDS = 3600;
    /** Own certificates closer than this to their end are warned about at start. */
    private static final Duration EXPIRY_WARNING = Duration.ofDays(30);

    private static final Logger LOG = LoggerFactory.getLogger(DeploymentTls.class);
    private static volatile DeploymentTls installed;

    private final SSLContext context;
    private final DeploymentTrustManager trust;
    private final X509Certificate certificate;
    private final String description;

    private DeploymentTls(SSLContext context, DeploymentTrustManager trust, X509Certificate certificate,
            String description) {
        this.context = context;
        this.trust = trust;
        this.certificate = certificate;
        this.description = description;
    }

    /**
     * Loads the key store, trust store and deny list {@code s} names and checks that they fit: the
     * key store holds exactly one private key, whose certificate the trust store's CA issued, which
     * is valid now and not denied.
     *
     * @throws TlsSetupException naming the file and parameter of the first fault (a wrong password
     *                           is reported as such, the password itself never)
     */
    public static DeploymentTls load(TlsSettings s) throws TlsSetupException {
        char[] password = s.readPassword();
        try {
            KeyStore keys = open(s.keyStore(), password, ModuleParameters.TLS_KEY_STORE.name());
            KeyStore trusted = open(s.trustStore(), password, ModuleParameters.TLS_TRUST_STORE.name());
            String alias = privateKeyAlias(keys, s.keyStore());
            Certificate[] rawChain = keys.getCertificateChain(alias);
            X509Certificate[] chain = Arrays.copyOf(rawChain, rawChain.length, X509Certificate[].class);
            Set<TrustAnchor> anchors = anchors(trusted, s.trustStore());
            DeniedSerials denied = s.deniedSerials() == null ? DeniedSerials.NONE
                    : DeniedSerials.read(s.deniedSerials().path(), s.deniedSerials().where(),
                            ModuleParameters.TLS_DENIED_SERIALS.name());
            checkOwnChain(chain, anchors, s);
            for (X509Certificate c : chain) {
                if (denied.denies(c.getSerialNumber())) {
                    throw new TlsSetupException(ModuleParameters.TLS_KEY_STORE.name(), s.keyStore().where() + ": "
                            + s.keyStore().path() + ": its certificate serial " + c.getSerialNumber().toString(16)
                            + " is on the deny list " + s.deniedSerials().path() + " (this host was revoked)");
                }
            }
            KeyManagerFactory kmf = KeyManagerFactory.getInstance("PKIX");
            kmf.init(keys, password);
            TrustManagerFactory tmf = TrustManagerFactory.getInstance("PKIX");
            tmf.init(trusted);
            X509ExtendedTrustManager pkix = null;
            for (TrustManager tm : tmf.getTrustManagers()) {
                if (tm instanceof X509ExtendedTrustManager x) {
                    pkix = x;
                }
            }
            if (pkix == null) {
                throw new TlsSetupException(null, "the JDK offers no PKIX trust manager");
            }
            DeploymentTrustManager trust = new DeploymentTrustManager(pkix, denied);
            SSLContext ctx = SSLContext.getInstance(PROTOCOL);
            ctx.init(kmf.getKeyManagers(), new TrustManager[] {trust}, null);
            ctx.getServerSessionContext().setSessionTimeout(SESSION_TIMEOUT_SECONDS);
            Instant end = chain[0].getNotAfter().toInstant();
            if (Duration.between(Instant.now(), end).compareTo(EXPIRY_WARNING) < 0) {
                LOG.warn(s.keyStore().where() + ": " + s.keyStore().path()
                        + ": its certificate ends on " + end + ": renew it (DeploymentCertificates host ... --renew)");
            }
            return new DeploymentTls(ctx, trust, chain[0], chain[0].getSubjectX500Principal().getName() + " from "
                    + s.keyStore().path());
        } catch (GeneralSecurityException e) {
            throw new TlsSetupException(null, s.keyStore().where() + ": TLS cannot be set up from "
                    + s.keyStore().path() + " and " + s.trustStore().path() + ": " + e, e);
        } finally {
            Arrays.fill(password, '\0');
        }
    }

    private static KeyStore open(TlsSettings.Named store, char[] password, String parameter) throws TlsSetupException {
        try {
            if (parameter.equals(ModuleParameters.TLS_KEY_STORE.name())) {
                TlsSettings.checkPrivate(store.path(), store.where(), parameter);
            } else {
                TlsSettings.checkTrusted(store.path(), store.where(), parameter);
            }
            byte[] bytes = Files.readAllBytes(store.path());
            // a PKCS12 file without a MAC loads with any password: whoever can write it needs none
            if (!Pkcs12.hasMac(bytes)) {
                throw new TlsSetupException(parameter, store.where() + ": " + store.path() + " is a PKCS12 store"
                        + " without an integrity check (no MAC, as a password-less store is): anyone who could write"
                        + " it could add a CA of their own; make it again with a password (bin/architecture certs)");
            }
            KeyStore ks = KeyStore.getInstance("PKCS12");
            ks.load(new java.io.ByteArrayInputStream(bytes), password);
            return ks;
        } catch (NoSuchFileException e) {
            throw new TlsSetupException(parameter, store.where() + ": no such key store " + store.path());
        } catch (IOException e) {
            if (e.getCause() instanceof UnrecoverableKeyException || String.valueOf(e.getMessage()).contains("password")) {
                throw new TlsSetupException(parameter, store.where() + ": " + store.path()
                        + ": wrong password, or not a PKCS12 key store", e);
            }
            throw new TlsSetupException(parameter, store.where() + ": " + store.path() + " cannot be read as a PKCS12"
                    + " key store: " + e.getMessage(), e);
        } catch (GeneralSecurityException e) {
            throw new TlsSetupException(parameter, store.where() + ": " + store.path() + " cannot be read as a PKCS12"
                    + " key store: " + e.getMessage(), e);
        }
    }

    private static String privateKeyAlias(KeyStore keys, TlsSettings.Named store) throws TlsSetupException,
            KeyStoreException {
        List<String> found = new ArrayList<>();
        for (String a : Collections.list(keys.aliases())) {
            if (keys.isKeyEntry(a) && keys.getCertificateChain(a) != null) {
                found.add(a);
            }
        }
        if (found.size() != 1) {
            throw new TlsSetupException(ModuleParameters.TLS_KEY_STORE.name(), store.where() + ": " + store.path() + " holds "
                    + found.size() + " private keys " + found + "; a host's key store holds exactly one");
        }
        return found.get(0);
    }

    private static Set<TrustAnchor> anchors(KeyStore trusted, TlsSettings.Named store) throws TlsSetupException,
            KeyStoreException {
        Set<TrustAnchor> out = new HashSet<>();
        for (String a : Collections.list(trusted.aliases())) {
            if (trusted.isCertificateEntry(a) && trusted.getCertificate(a) instanceof X509Certificate c) {
                out.add(new TrustAnchor(c, null));
            }
        }
        if (out.isEmpty()) {
            throw new TlsSetupException(ModuleParameters.TLS_TRUST_STORE.name(), store.where() + ": " + store.path()
                    + " holds no trusted certificate (it should hold the deployment's CA certificate)");
        }
        return out;
    }

    private static void checkOwnChain(X509Certificate[] chain, Set<TrustAnchor> anchors, TlsSettings s)
            throws TlsSetupException, GeneralSecurityException {
        X509Certificate own = chain[0];
        String what = s.keyStore().where() + ": " + s.keyStore().path() + ": its certificate "
                + own.getSubjectX500Principal().getName();
        try {
            own.checkValidity();
        } catch (CertificateExpiredException e) {
            throw new TlsSetupException(ModuleParameters.TLS_KEY_STORE.name(), what + " expired on "
                    + own.getNotAfter().toInstant() + ": issue a new one (DeploymentCertificates host ... --renew)");
        } catch (CertificateNotYetValidException e) {
            throw new TlsSetupException(ModuleParameters.TLS_KEY_STORE.name(), what + " is valid only from "
                    + own.getNotBefore().toInstant());
        }
        List<X509Certificate> path = new ArrayList<>();
        for (X509Certificate c : chain) {
            boolean isAnchor = anchors.stream().anyMatch(a -> a.getTrustedCert().equals(c));
            if (!isAnchor) {
                path.add(c);
            }
        }
        PKIXParameters params = new PKIXParameters(anchors);
        params.setRevocationEnabled(false);
        try {
            CertPathValidator.getInstance("PKIX").validate(CertificateFactory.getInstance("X.509")
                    .generateCertPath(path), params);
        } catch (CertPathValidatorException e) {
            throw new TlsSetupException(ModuleParameters.TLS_KEY_STORE.name(), what + " is not issued by the CA of "
                    + s.trustStore().where() + " (" + s.trustStore().path() + "): " + e.getMessage()
                    + "; the two stores belong to different deployments");
        }
    }

    /**
     * Makes {@code tls} this JVM's TLS: from now on the RMI endpoints it exports and the stubs it
     * calls speak TLS. Installing the same again does nothing.
     *
     * @throws IllegalStateException if another one was installed before
     */
    public static synchronized void install(DeploymentTls tls) {
        if (installed != null && installed != tls) {
            throw new IllegalStateException("this JVM already speaks TLS as " + installed.description
                    + "; it cannot become " + tls.description);
        }
        installed = tls;
    }

    /** The TLS this JVM speaks, if it was {@linkplain #install installed}. */
    public static Optional<DeploymentTls> installed() {
        return Optional.ofNullable(installed);
    }

    /** This host's own certificate. */
    public X509Certificate certificate() {
        return certificate;
    }

    /** The SSL context (TLS 1.3, this host's key, the deployment's trust). */
    public SSLContext context() {
        return context;
    }

    /**
     * Connects to {@code host:port} and completes the TLS handshake as a client: the server's
     * certificate must be the deployment's and name {@code host}.
     *
     * @throws IOException if the connection or the handshake fails or takes longer than its timeout
     */
    public SSLSocket connect(String host, int port, int connectTimeoutMillis) throws IOException {
        Socket raw = new Socket();
        try {
            raw.connect(new InetSocketAddress(host, port), connectTimeoutMillis);
            // the handshake's small messages would otherwise wait on delayed ACKs (Nagle), ~40 ms each
            raw.setTcpNoDelay(true);
            raw.setSoTimeout(HANDSHAKE_TIMEOUT_MILLIS);
            SSLSocket s = (SSLSocket) context.getSocketFactory().createSocket(raw, host, port, true);
            SSLParameters p = s.getSSLParameters();
            p.setProtocols(new String[] {PROTOCOL});
            p.setEndpointIdentificationAlgorithm("HTTPS");
            s.setSSLParameters(p);
            s.setUseClientMode(true);
            s.startHandshake();
            raw.setSoTimeout(0);
            return s;
        } catch (IOException | RuntimeException e) {
            raw.close();
            throw e;
        }
    }

    /**
     * A server socket on {@code bind:port} (every address where {@code bind} is null) whose
     * {@code accept()} returns only connections that completed the handshake with a certificate
     * of the deployment; refusals are logged.
     */
    public ServerSocket listen(InetAddress bind, int port, int backlog) throws IOException {
        return new TlsServerSocket(this, new InetSocketAddress(bind, port), backlog);
    }

    /** Layers TLS as the server over an accepted connection (handshake not started). */
    SSLSocket serverSide(Socket raw) throws IOException {
        SSLSocket s = (SSLSocket) context.getSocketFactory().createSocket(raw, null, true);
        SSLParameters p = s.getSSLParameters();
        p.setProtocols(new String[] {PROTOCOL});
        p.setNeedClientAuth(true);
        s.setSSLParameters(p);
        s.setUseClientMode(false);
        return s;
    }

    /**
     * Checks a completed session's peer again: a resumed session carries the certificate of its
     * first handshake, which may have been denied or have expired since.
     *
     * @throws SSLPeerUnverifiedException if the peer presented no certificate
     * @throws java.security.cert.CertificateException if it is denied or no longer valid
     */
    void recheck(SSLSession session) throws SSLPeerUnverifiedException, java.security.cert.CertificateException {
        Certificate[] peer = session.getPeerCertificates();
        X509Certificate[] chain = Arrays.copyOf(peer, peer.length, X509Certificate[].class);
        chain[0].checkValidity();
        trust.checkDenied(chain);
    }

    @Override
    public String toString() {
        return "DeploymentTls[" + description + "]";
    }
}
