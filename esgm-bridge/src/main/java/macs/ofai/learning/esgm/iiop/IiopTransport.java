package macs.ofai.learning.esgm.iiop;

import java.net.InetAddress;
import java.net.UnknownHostException;
import java.util.ArrayList;
import java.util.List;
import java.util.Properties;

import macs.ofai.learning.modules.management.DeploymentTls;

/**
 * How the bridge's ORBs may talk (DESIGN.md sections 9 and 10): plain IIOP to loopback only
 * ({@link LoopbackSocketFactory}) unless a closed lab network is declared; where this JVM has the
 * deployment's TLS installed, IIOP over TLS to every endpoint that offers it (JacORB's SSL support
 * with {@link TlsSocketFactory}); a TLS server ORB listens for TLS only and requires a client
 * certificate. Also reads what an ESGM location names, so that a module can refuse a location it
 * would not be allowed to reach at start rather than at the first pull.
 */
public final class IiopTransport {

    /** JacORB's association options (CORBA Security): EstablishTrustInTarget | EstablishTrustInClient. */
    private static final String MUTUAL = "60";

    private IiopTransport() {
    }

    /** One address of a location: its host, and whether the location asks for TLS there (ssliop). */
    public record Endpoint(String host, boolean tls) {
        /** Whether the host is a loopback address (an unknown host is not). */
        public boolean loopback() {
            try {
                return InetAddress.getByName(host).isLoopbackAddress();
            } catch (UnknownHostException e) {
                return false;
            }
        }
    }

    /**
     * The addresses a {@code corbaloc:} or {@code corbaname:} URL names ({@code corbaloc:[iiop|ssliop]:
     * host[:port][,more]/key}); empty for an {@code IOR:} (whose addresses only the ORB reads; the
     * socket factories still refuse what is not allowed) or anything else.
     */
    public static List<Endpoint> endpoints(String url) {
        String s = url.strip();
        String rest;
        if (s.regionMatches(true, 0, "corbaloc:", 0, 9)) {
            rest = s.substring(9);
        } else if (s.regionMatches(true, 0, "corbaname:", 0, 10)) {
            rest = s.substring(10);
        } else {
            return List.of();
        }
        int end = rest.length();
        for (char c : new char[] {'/', '#'}) {
            int i = rest.indexOf(c);
            if (i >= 0 && i < end) {
                end = i;
            }
        }
        List<Endpoint> out = new ArrayList<>();
        for (String addr : rest.substring(0, end).split(",")) {
            int colon = addr.indexOf(':');
            if (colon < 0) {
                continue; // rir: and the like name no host
            }
            String protocol = addr.substring(0, colon).toLowerCase(java.util.Locale.ROOT);
            String hostPort = addr.substring(colon + 1);
            if (hostPort.matches("\\d+\\.\\d+@.*")) {
                hostPort = hostPort.substring(hostPort.indexOf('@') + 1); // GIOP version prefix
            }
            String host;
            if (hostPort.startsWith("[")) {
                host = hostPort.substring(1, Math.max(1, hostPort.indexOf(']')));
            } else {
                int c = hostPort.indexOf(':');
                host = c < 0 ? hostPort : hostPort.substring(0, c);
            }
            if (!host.isEmpty() && (protocol.isEmpty() || protocol.equals("iiop") || protocol.equals("ssliop"))) {
                out.add(new Endpoint(host, protocol.equals("ssliop")));
            }
        }
        return out;
    }

    /**
     * {@code url} with GIOP 1.2 stated for every {@code ssliop} address that states no version.
     * JacORB 3.9 reads such an address as GIOP 1.0, whose profiles carry no tagged components: the
     * SSL component the {@code ssliop} protocol stands for is lost and the ORB would connect in
     * plain IIOP (which the TLS port refuses). Other URLs are returned unchanged.
     */
    public static String giop12ForSsliop(String url) {
        String s = url.strip();
        int start;
        if (s.regionMatches(true, 0, "corbaloc:", 0, 9)) {
            start = 9;
        } else if (s.regionMatches(true, 0, "corbaname:", 0, 10)) {
            start = 10;
        } else {
            return url;
        }
        int end = s.length();
        for (char c : new char[] {'/', '#'}) {
            int i = s.indexOf(c, start);
            if (i >= 0 && i < end) {
                end = i;
            }
        }
        StringBuilder b = new StringBuilder(s.substring(0, start));
        String[] addresses = s.substring(start, end).split(",", -1);
        for (int i = 0; i < addresses.length; i++) {
            String a = addresses[i];
            if (a.regionMatches(true, 0, "ssliop:", 0, 7) && !a.substring(7).matches("\\d+\\.\\d+@.*")) {
                a = a.substring(0, 7) + "1.2@" + a.substring(7);
            }
            b.append(i > 0 ? "," : "").append(a);
        }
        return b.append(s.substring(end)).toString();
    }

    /**
     * Adds to an ORB's properties what its outgoing connections may be: plain to loopback only
     * (anywhere where {@code plainOnNetwork}), and over the deployment's TLS to endpoints that
     * offer it where this JVM has TLS installed.
     */
    public static void client(Properties p, boolean plainOnNetwork) {
        if (!plainOnNetwork) {
            p.setProperty("jacorb.net.socket_factory", LoopbackSocketFactory.class.getName());
        }
        if (DeploymentTls.installed().isPresent()) {
            ssl(p);
            p.setProperty("jacorb.security.ssl.client.supported_options", MUTUAL);
            p.setProperty("jacorb.security.ssl.client.required_options", "0");
        }
    }

    /**
     * Adds to a server ORB's properties a TLS-only endpoint on {@code port} of its OAIAddr: SSL
     * required with a client certificate, no plain acceptor, IORs carrying the SSL component.
     *
     * @throws IllegalStateException if this JVM has no TLS installed
     */
    public static void tlsServer(Properties p, int port) {
        if (DeploymentTls.installed().isEmpty()) {
            throw new IllegalStateException("an IIOP server over TLS needs this JVM's TLS settings");
        }
        ssl(p);
        p.setProperty("OASSLPort", Integer.toString(port));
        p.setProperty("jacorb.security.ssl.server.supported_options", MUTUAL);
        p.setProperty("jacorb.security.ssl.server.required_options", MUTUAL);
        p.setProperty("jacorb.security.ssl.client.supported_options", MUTUAL);
        p.setProperty("jacorb.security.ssl.client.required_options", "0");
    }

    private static void ssl(Properties p) {
        p.setProperty("jacorb.security.support_ssl", "on");
        p.setProperty("jacorb.ssl.socket_factory", TlsSocketFactory.class.getName());
        p.setProperty("jacorb.ssl.server_socket_factory", TlsServerSocketFactory.class.getName());
    }
}
