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
 * whose servant is reachable as {@code corbaloc::host:port/ESGM}, with a stable object key (a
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
    private final Thread runner;

    private RobotEsgmServer(ORB orb, String host, int port, Thread runner) {
        this.orb = orb;
        this.host = host;
        this.port = port;
        this.runner = runner;
    }

    /**
     * Starts serving {@code esgm} on {@code host:port} (port 0: a free one).
     *
     * @throws IllegalStateException naming host and port when the ORB cannot serve there
     */
    public static RobotEsgmServer start(RobotEsgm esgm, String host, int port) {
        int actual = port != 0 ? port : EsgmSimulator.freePort(host);
        Properties props = EsgmOrbs.serverProperties(host, actual, IMPL_NAME);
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
            return new RobotEsgmServer(orb, host, actual, t);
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

    /** Its corbaloc URL. */
    public String corbaloc() {
        return "corbaloc::" + host + ":" + port + "/" + OBJECT_KEY;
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
