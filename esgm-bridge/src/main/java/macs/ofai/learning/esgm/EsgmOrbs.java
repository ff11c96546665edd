package macs.ofai.learning.esgm;

import java.util.Properties;

import org.omg.CORBA.ORB;

/**
 * JacORB ORBs set up the way the bridge and the simulator need them (recipes/jacorb.md): loopback
 * by default, and every remote call bounded in time, so that no process waits for ever on a
 * server that went away or never answers.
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
        Properties p = base("127.0.0.1");
        p.setProperty("jacorb.connection.client.connect_timeout", Long.toString(connectTimeoutMillis));
        p.setProperty("jacorb.connection.client.pending_reply_timeout", Long.toString(replyTimeoutMillis));
        // The bridge retries with its own back-off; JacORB's own retries (default 5 x 500 ms) would
        // only hide an outage from it.
        p.setProperty("jacorb.retries", "0");
        p.setProperty("jacorb.retry_interval", "0");
        return p;
    }

    /** A new client ORB (see {@link #clientProperties}). */
    public static ORB newClientOrb(long connectTimeoutMillis, long replyTimeoutMillis) {
        return ORB.init(new String[0], clientProperties(connectTimeoutMillis, replyTimeoutMillis));
    }

    /**
     * Properties of a server ORB listening on {@code host:port} (0 = an ephemeral port) whose
     * persistent POAs have stable object keys under {@code implName}.
     */
    public static Properties serverProperties(String host, int port, String implName) {
        Properties p = base(host);
        p.setProperty("OAPort", Integer.toString(port));
        p.setProperty("jacorb.implname", implName);
        // A server that only answers needs no long client-side waits, but bound them anyway.
        p.setProperty("jacorb.connection.client.pending_reply_timeout", "5000");
        p.setProperty("jacorb.connection.client.connect_timeout", "5000");
        p.setProperty("jacorb.retries", "0");
        return p;
    }
}
