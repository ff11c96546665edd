package macs.ofai.learning.esgm;

import java.util.Properties;

import org.omg.CORBA.ORB;

import macs.ofai.learning.esgm.iiop.IiopTransport;
import macs.ofai.learning.esgm.iiop.LoopbackSocketFactory;

/**
 * JacORB ORBs set up the way the bridge and the simulator need them (recipes/jacorb.md): loopback
 * by default, and every remote call bounded in time, so that no process waits for ever on a
 * server that went away or never answers. Across hosts (DESIGN.md sections 9 and 10): plain IIOP
 * connects to loopback addresses only, unless a closed lab network is declared; where the JVM has
 * the deployment's TLS installed, IIOP over TLS ({@link IiopTransport}).
 */
public final class EsgmOrbs {
    private EsgmOrbs() {
    }

    /** The properties every ORB of ours gets: JacORB's classes, and an address to listen on. */
    private static Properties base(String host) {
        Properties p = new Properties();
        p.setProperty("org.omg.CORBA.ORBClass", "org.jacorb.orb.ORB");
        p.setProperty("org.omg.CORBA.ORBSingletonClass", "org.jacorb.orb.ORBSingleton");
        // Without OAIAddr JacORB listens on every interface and writes the external address into IORs.
        p.setProperty("OAIAddr", host);
        return p;
    }

    /**
     * Properties of a client ORB whose calls fail (org.omg.CORBA.TIMEOUT, TRANSIENT or COMM_FAILURE)
     * instead of hanging.
     *
     * @param connectTimeoutMillis how long opening a connection may take
     * @param replyTimeoutMillis   how long a request may wait for its reply
     */
    public static Properties clientProperties(long connectTimeoutMillis, long replyTimeoutMillis) {
        return clientProperties(connectTimeoutMillis, replyTimeoutMillis, false);
    }

    /**
     * As {@link #clientProperties(long, long)}; {@code plainOnNetwork} lets plain IIOP reach hosts
     * other than loopback (a closed lab network only).
     */
    public static Properties clientProperties(long connectTimeoutMillis, long replyTimeoutMillis, boolean plainOnNetwork) {
        Properties p = base("127.0.0.1");
        IiopTransport.client(p, plainOnNetwork);
        p.setProperty("jacorb.connection.client.connect_timeout", Long.toString(connectTimeoutMillis));
        p.setProperty("jacorb.connection.client.pending_reply_timeout", Long.toString(replyTimeoutMillis));
        // The bridge retries with its own back-off; JacORB's own retries (default 5 x 500 ms) would
        // only hide an outage from it.
        p.setProperty("jacorb.retries", "0");
        p.setProperty("jacorb.retry_interval", "0");
        return p;
    }

    /** A new client ORB (see {@link #clientProperties(long, long)}). */
    public static ORB newClientOrb(long connectTimeoutMillis, long replyTimeoutMillis) {
        return newClientOrb(connectTimeoutMillis, replyTimeoutMillis, false);
    }

    /** A new client ORB (see {@link #clientProperties(long, long, boolean)}). */
    public static ORB newClientOrb(long connectTimeoutMillis, long replyTimeoutMillis, boolean plainOnNetwork) {
        return ORB.init(new String[0], clientProperties(connectTimeoutMillis, replyTimeoutMillis, plainOnNetwork));
    }

    /**
     * Properties of a server ORB listening on {@code host:port} (0 = an ephemeral port) whose
     * persistent POAs have stable object keys under {@code implName}.
     */
    public static Properties serverProperties(String host, int port, String implName) {
        return serverProperties(host, port, implName, false);
    }

    /**
     * As {@link #serverProperties(String, int, String)}; {@code plainOnNetwork} lets the ORB's own
     * outgoing plain IIOP (to a naming service, say) reach hosts other than loopback.
     */
    public static Properties serverProperties(String host, int port, String implName, boolean plainOnNetwork) {
        Properties p = base(host);
        if (!plainOnNetwork) {
            p.setProperty("jacorb.net.socket_factory", LoopbackSocketFactory.class.getName());
        }
        // on loopback: only this user's connections (other users of the machine read nothing)
        p.setProperty("jacorb.net.server_socket_factory", macs.ofai.learning.esgm.iiop.SameUserServerSocketFactory.class
                .getName());
        p.setProperty("OAPort", Integer.toString(port));
        p.setProperty("jacorb.implname", implName);
        // A server that only answers needs no long client-side waits, but bound them anyway.
        p.setProperty("jacorb.connection.client.pending_reply_timeout", "5000");
        p.setProperty("jacorb.connection.client.connect_timeout", "5000");
        p.setProperty("jacorb.retries", "0");
        return p;
    }

    /**
     * Properties of a server ORB listening for IIOP over the deployment's TLS only, on {@code
     * host:port} ({@code corbaloc:ssliop:host:port/Key}), requiring a client certificate; its own
     * outgoing connections as {@link #clientProperties(long, long)}'s.
     *
     * @throws IllegalStateException if this JVM has no TLS installed
     */
    public static Properties tlsServerProperties(String host, int port, String implName) {
        Properties p = serverProperties(host, port, implName, false);
        IiopTransport.tlsServer(p, port);
        return p;
    }
}
