package macs.ofai.learning.modules.management;

import java.net.InetAddress;
import java.net.Socket;
import java.net.UnknownHostException;
import java.security.cert.CertificateException;
import java.security.cert.CertificateParsingException;
import java.security.cert.X509Certificate;
import java.util.ArrayList;
import java.util.Collection;
import java.util.List;

import javax.net.ssl.SSLEngine;
import javax.net.ssl.SSLSocket;
import javax.net.ssl.X509ExtendedTrustManager;

/**
 * Decides whether a peer belongs to the deployment (DESIGN.md section 9): its certificate chain must
 * lead to the deployment's CA and be valid today (the JDK's PKIX trust manager over the trust
 * store decides that, and, on a client socket, checks the server's certificate against the host
 * name it was reached by), no certificate of the chain may be on the {@link DeniedSerials deny
 * list}, and the peer's own certificate must name the address the connection comes from or goes to
 * (an IP address or a DNS name that resolves to it in its subject alternative names), in both
 * directions.
 */
final class DeploymentTrustManager extends X509ExtendedTrustManager {

    /** A certificate of the CA that is refused all the same. */
    static final class DeniedCertificateException extends CertificateException {
        private static final long serialVersionUID = 1L;

        DeniedCertificateException(String message) {
            super(message);
        }
    }

    /** A certificate of the CA presented from (or at) an address it does not name. */
    static final class WrongPeerException extends CertificateException {
        private static final long serialVersionUID = 1L;

        WrongPeerException(String message) {
            super(message);
        }
    }

    private static final int SAN_DNS = 2;
    private static final int SAN_IP = 7;

    private final X509ExtendedTrustManager pkix;
    private final DeniedSerials denied;

    DeploymentTrustManager(X509ExtendedTrustManager pkix, DeniedSerials denied) {
        this.pkix = pkix;
        this.denied = denied;
    }

    @Override
    public void checkClientTrusted(X509Certificate[] chain, String authType, Socket socket) throws CertificateException {
        pkix.checkClientTrusted(chain, authType, socket);
        checkDenied(chain);
        checkNamesPeer(chain[0], socket.getInetAddress(), null);
    }

    @Override
    public void checkServerTrusted(X509Certificate[] chain, String authType, Socket socket) throws CertificateException {
        pkix.checkServerTrusted(chain, authType, socket);
        checkDenied(chain);
        String host = socket instanceof SSLSocket s && s.getHandshakeSession() != null
                ? s.getHandshakeSession().getPeerHost() : null;
        checkNamesPeer(chain[0], socket.getInetAddress(), host);
    }

    @Override
    public void checkClientTrusted(X509Certificate[] chain, String authType, SSLEngine engine) throws CertificateException {
        pkix.checkClientTrusted(chain, authType, engine);
        checkDenied(chain);
        checkNamesPeer(chain[0], resolve(engine.getPeerHost()), null);
    }

    @Override
    public void checkServerTrusted(X509Certificate[] chain, String authType, SSLEngine engine) throws CertificateException {
        pkix.checkServerTrusted(chain, authType, engine);
        checkDenied(chain);
        checkNamesPeer(chain[0], resolve(engine.getPeerHost()), engine.getPeerHost());
    }

    /** Without a connection the peer's address is unknown: such checks are refused. */
    @Override
    public void checkClientTrusted(X509Certificate[] chain, String authType) throws CertificateException {
        throw new CertificateException("a deployment peer is only checked on a connection");
    }

    /** Without a connection the peer's address is unknown: such checks are refused. */
    @Override
    public void checkServerTrusted(X509Certificate[] chain, String authType) throws CertificateException {
        throw new CertificateException("a deployment peer is only checked on a connection");
    }

    @Override
    public X509Certificate[] getAcceptedIssuers() {
        return pkix.getAcceptedIssuers();
    }

    /** @throws DeniedCertificateException if a certificate of the chain is on the deny list */
    void checkDenied(X509Certificate[] chain) throws DeniedCertificateException {
        for (X509Certificate c : chain) {
            if (denied.denies(c.getSerialNumber())) {
                throw new DeniedCertificateException("certificate " + c.getSubjectX500Principal().getName()
                        + " serial " + c.getSerialNumber().toString(16) + " is on the deployment's deny list");
            }
        }
    }

    private static InetAddress resolve(String host) throws CertificateException {
        if (host == null) {
            throw new WrongPeerException("the peer's address is unknown");
        }
        try {
            return InetAddress.getByName(host);
        } catch (UnknownHostException e) {
            throw new WrongPeerException("the peer's host " + host + " is unknown");
        }
    }

    /**
     * @throws WrongPeerException unless {@code cert} names {@code address} (an IP entry equal to it,
     *                            a DNS entry equal to {@code hostName}, or a DNS entry resolving to it)
     */
    static void checkNamesPeer(X509Certificate cert, InetAddress address, String hostName) throws CertificateException {
        List<String> dns = new ArrayList<>();
        List<String> ips = new ArrayList<>();
        Collection<List<?>> sans;
        try {
            sans = cert.getSubjectAlternativeNames();
        } catch (CertificateParsingException e) {
            throw new WrongPeerException("certificate " + cert.getSubjectX500Principal().getName()
                    + ": unreadable subject alternative names");
        }
        if (sans != null) {
            for (List<?> san : sans) {
                int type = (Integer) san.get(0);
                if (type == SAN_IP) {
                    ips.add((String) san.get(1));
                } else if (type == SAN_DNS) {
                    dns.add((String) san.get(1));
                }
            }
        }
        for (String ip : ips) {
            try {
                if (InetAddress.getByName(ip).equals(address)) {
                    return;
                }
            } catch (UnknownHostException e) {
                // an IP entry is a literal; one that is not cannot match
            }
        }
        for (String name : dns) {
            if (hostName != null && name.equalsIgnoreCase(hostName)) {
                return;
            }
        }
        for (String name : dns) {
            try {
                for (InetAddress a : InetAddress.getAllByName(name)) {
                    if (a.equals(address)) {
                        return;
                    }
                }
            } catch (UnknownHostException e) {
                // a name that does not resolve here names no address of this peer
            }
        }
        throw new WrongPeerException("certificate " + cert.getSubjectX500Principal().getName() + " names "
                + (ips.isEmpty() && dns.isEmpty() ? "no address" : String.join(", ", ips) + (ips.isEmpty() || dns.isEmpty() ? "" : ", ")
                        + String.join(", ", dns))
                + ", not the peer's address " + (address == null ? "(unknown)" : address.getHostAddress()));
    }
}
