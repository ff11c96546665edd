package macs.ofai.robot.esgm;

import java.nio.charset.StandardCharsets;
import java.util.Properties;

import org.omg.CORBA.ORB;
import org.omg.CORBA.Policy;
import org.omg.PortableServer.IdAssignmentPolicyValue;
import org.omg.PortableServer.LifespanPolicyValue;
import org.omg.PortableServer.POA;
import org.omg.PortableServer.POAHelper;

import macs.ofai.learning.esgm.EsgmOrbs;
import macs.ofai.learning.esgm.simulator.EsgmSimulator;

/**
 * Serves a {@link RobotEsgm} over IIOP: a JacORB ORB on {@code host:port} (loopback by default)
 * whose servant is reachable as {@code corbaloc::host:port/ESGM} — on any other address only over
 * the deployment's TLS ({@code corbaloc:ssliop:1.2@host:port/ESGM}, mutual), or plain where a closed
 * lab network is declared — with a stable object key (a
 * persistent POA under the implementation name {@value #IMPL_NAME}), so that the robot restarted
 * on the same port is the same object to its readers.
 */
public final class RobotEsgmServer implements AutoCloseable {
    /** The object key in corbaloc URLs. */
    public static final String OBJECT_KEY = "ESGM";
    /** The JacORB implementation name of the persistent POA. */
    public static final String IMPL_NAME = "Kurt2RobotESGM";
    /** The robot's default port (the ESGM simulator's is 20570). */
    public static final int DEFAULT_PORT = 20571;

    private final ORB orb;
    private final String host;
    private final int port;
    private final boolean tls;
    private final Thread runner;

    private RobotEsgmServer(ORB orb, String host, int port, boolean tls, Thread runner) {
        this.orb = orb;
        this.host = host;
        this.port = port;
        this.tls = tls;
        this.runner = runner;
    }

    /**
     * Starts serving {@code esgm} over plain IIOP on {@code host:port} (port 0: a free one),
     * which must be a loopback address.
     *
     * @throws IllegalStateException naming host and port when the ORB cannot serve there, or the
     *         host is not a loopback address
     */
    public static RobotEsgmServer start(RobotEsgm esgm, String host, int port) {
        return start(esgm, host, port, EsgmSimulator.Transport.PLAIN);
    }

    /**
     * Starts serving {@code esgm} on {@code host:port} (port 0: a free one) over {@code transport}:
     * plain IIOP on a loopback address only, IIOP over the deployment's TLS (installed in this
     * JVM; a client certificate is required), or plain on a closed lab network.
     *
     * @throws IllegalStateException naming host and port when the ORB cannot serve there, or plain
     *         IIOP is asked for on an address that is not loopback
     */
    public static RobotEsgmServer start(RobotEsgm esgm, String host, int port, EsgmSimulator.Transport transport) {
        boolean tls = transport == EsgmSimulator.Transport.TLS;
        if (transport == EsgmSimulator.Transport.PLAIN && !loopback(host)) {
            throw new IllegalStateException("the robot's ESGM on " + host + " (not a loopback address) would serve every"
                    + " sensor stream in plain IIOP to anyone: serve it over TLS (--tls <host folder>, made by bin/architecture"
                    + " certs), or give --plain-iiop-on-network on a closed lab network");
        }
        int actual = port != 0 ? port : EsgmSimulator.freePort(host);
        Properties props = tls ? EsgmOrbs.tlsServerProperties(host, actual, IMPL_NAME)
                : EsgmOrbs.serverProperties(host, actual, IMPL_NAME, transport == EsgmSimulator.Transport.PLAIN_ON_NETWORK);
        props.setProperty("jacorb.orb.objectKeyMap." + OBJECT_KEY, IMPL_NAME + "/RobotPOA/" + OBJECT_KEY);
        ORB orb = ORB.init(new String[0], props);
        try {
            POA root = POAHelper.narrow(orb.resolve_initial_references("RootPOA"));
            Policy[] policies = {
                root.create_lifespan_policy(LifespanPolicyValue.PERSISTENT),
                root.create_id_assignment_policy(IdAssignmentPolicyValue.USER_ID),
            };
            POA poa = root.create_POA("RobotPOA", root.the_POAManager(), policies);
            poa.activate_object_with_id(OBJECT_KEY.getBytes(StandardCharsets.US_ASCII), esgm);
            root.the_POAManager().activate();
            Thread t = new Thread(orb::run, "robot ESGM ORB :" + actual);
            t.setDaemon(true);
            t.start();
            return new RobotEsgmServer(orb, host, actual, tls, t);
        } catch (Exception e) {
            orb.shutdown(false);
            orb.destroy();
            throw new IllegalStateException("the robot's ESGM could not start on " + host + ":" + actual + ": " + e, e);
        }
    }

    /** The port it listens on. */
    public int port() {
        return port;
    }

    /** Its corbaloc URL ({@code corbaloc:ssliop:1.2@host:port/ESGM} over TLS). */
    public String corbaloc() {
        return "corbaloc:" + (tls ? "ssliop:1.2@" : ":") + host + ":" + port + "/" + OBJECT_KEY;
    }

    private static boolean loopback(String host) {
        try {
            return java.net.InetAddress.getByName(host).isLoopbackAddress();
        } catch (java.net.UnknownHostException e) {
            return false;
        }
    }

    /** Stops serving (never from inside a request: recipes/jacorb.md). */
    @Override
    public void close() {
        orb.shutdown(true);
        orb.destroy();
        try {
            runner.join(5000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
