package macs.ofai.learning.esgm.simulator;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.function.LongSupplier;

import org.omg.CORBA.ORB;
import org.omg.CORBA.Policy;
import org.omg.CosNaming.NameComponent;
import org.omg.CosNaming.NamingContextExt;
import org.omg.CosNaming.NamingContextExtHelper;
import org.omg.PortableServer.IdAssignmentPolicyValue;
import org.omg.PortableServer.LifespanPolicyValue;
import org.omg.PortableServer.POA;
import org.omg.PortableServer.POAHelper;

import macs.ofai.learning.command.CommandLine;
import macs.ofai.learning.esgm.EsgmOrbs;
import macs.ofai.learning.modules.management.DeploymentTls;
import macs.ofai.learning.modules.management.TlsSettings;
import macs.ofai.learning.modules.management.TlsSetupException;

/**
 * Serves a {@link SimulationScript} as an ESGM over IIOP: a JacORB ORB on {@code host:port}
 * (loopback by default) whose servant is reachable as {@code corbaloc::host:port/ESGM}, and
 * optionally bound under a name in a naming service.
 *
 * <p>The object key is stable (a persistent POA under the implementation name
 * {@value #IMPL_NAME}), so a simulator restarted on the same port is the same object to its
 * clients. As a command:
 * <pre>
 * java macs.ofai.learning.esgm.simulator.EsgmSimulator [--port P] [--host H] [--speed S]
 *     [--outcomes 10110010] [--seed N] [--script FILE] [--write-script FILE]
 *     [--naming-service corbaloc::127.0.0.1:P/NameService] [--name ESGM] [--history N] [--loop]
 *     [--tls HOST_FOLDER | --plain-iiop-on-network]
 * </pre>
 * On a host address that is not loopback it serves IIOP over the deployment's TLS only ({@code
 * --tls} names this host's folder made by DeploymentCertificates; the URL is then {@code
 * corbaloc:ssliop:1.2@host:port/ESGM}), or plain IIOP with {@code --plain-iiop-on-network} (a closed lab
 * network only; a warning is printed); without either it refuses to start.
 * It prints the corbaloc URL and serves until two seconds (script time) after the script's last frame,
 * or, with --loop or --speed 0 (everything at once), until ENTER or SIGTERM; then it exits.
 */
public final class EsgmSimulator implements AutoCloseable {

    /** The object key of the servant in corbaloc URLs. */
    public static final String OBJECT_KEY = "ESGM";
    /** The JacORB implementation name of the persistent POA. */
    public static final String IMPL_NAME = "ESGMSimulator";
    /** The default port. */
    public static final int DEFAULT_PORT = 20570;

    private final ORB orb;
    private final String host;
    private final int port;
    private final boolean tls;
    private final Thread runner;

    private EsgmSimulator(ORB orb, String host, int port, boolean tls, Thread runner) {
        this.orb = orb;
        this.host = host;
        this.port = port;
        this.tls = tls;
        this.runner = runner;
    }

    /**
     * A script clock that starts at {@code origin} now and runs {@code speed} times as fast as
     * the wall clock; speed 0 or less means "everything at once".
     */
    public static LongSupplier clock(long origin, double speed) {
        if (speed <= 0) {
            return () -> Long.MAX_VALUE;
        }
        long t0 = System.nanoTime();
        return () -> origin + (long) ((System.nanoTime() - t0) / 1e6 * speed);
    }

    /**
     * Starts serving.
     *
     * @param script        what to serve
     * @param host          the address to listen on (127.0.0.1 by default)
     * @param port          the port (0 = an ephemeral one)
     * @param clock         the script clock (see {@link #clock})
     * @param history       frames held per stream (0 = all)
     * @param namingService corbaloc URL of a naming service to bind into, or null
     * @param name          the name to bind under
     */
    public static EsgmSimulator start(SimulationScript script, String host, int port, LongSupplier clock,
            int history, String namingService, String name) {
        return start(script, host, port, clock, history, namingService, name, Transport.PLAIN);
    }

    /** How the simulator serves. */
    public enum Transport {
        /** Plain IIOP; its own outgoing connections (to a naming service) to loopback only. */
        PLAIN,
        /** IIOP over this JVM's installed deployment TLS only, requiring a client certificate. */
        TLS,
        /** Plain IIOP, outgoing connections to any host: a closed lab network only. */
        PLAIN_ON_NETWORK
    }

    /** As {@link #start(SimulationScript, String, int, LongSupplier, int, String, String)}, over {@code transport}. */
    public static EsgmSimulator start(SimulationScript script, String host, int port, LongSupplier clock,
            int history, String namingService, String name, Transport transport) {
        int actualPort = port != 0 ? port : freePort(host);
        boolean tls = transport == Transport.TLS;
        java.util.Properties props = tls ? EsgmOrbs.tlsServerProperties(host, actualPort, IMPL_NAME)
                : EsgmOrbs.serverProperties(host, actualPort, IMPL_NAME, transport == Transport.PLAIN_ON_NETWORK);
        // corbaloc::host:port/ESGM maps to the persistent object's full key.
        props.setProperty("jacorb.orb.objectKeyMap." + OBJECT_KEY, IMPL_NAME + "/ESGMPOA/" + OBJECT_KEY);
        ORB orb = ORB.init(new String[0], props);
        try {
            POA root = POAHelper.narrow(orb.resolve_initial_references("RootPOA"));
            Policy[] policies = {
                root.create_lifespan_policy(LifespanPolicyValue.PERSISTENT),
                root.create_id_assignment_policy(IdAssignmentPolicyValue.USER_ID),
            };
            POA poa = root.create_POA("ESGMPOA", root.the_POAManager(), policies);
            ScriptedEsgm servant = new ScriptedEsgm(script, clock, history);
            poa.activate_object_with_id(OBJECT_KEY.getBytes(java.nio.charset.StandardCharsets.US_ASCII), servant);
            root.the_POAManager().activate();
            org.omg.CORBA.Object ref = poa.id_to_reference(OBJECT_KEY.getBytes(java.nio.charset.StandardCharsets.US_ASCII));
            if (namingService != null) {
                NamingContextExt nc = NamingContextExtHelper.narrow(orb.string_to_object(namingService));
                nc.rebind(new NameComponent[] {new NameComponent(name, "")}, ref);
            }
            Thread t = new Thread(orb::run, "ESGM simulator ORB :" + actualPort);
            t.setDaemon(true);
            t.start();
            return new EsgmSimulator(orb, host, actualPort, tls, t);
        } catch (Exception e) {
            orb.shutdown(false);
            orb.destroy();
            throw new IllegalStateException("ESGM simulator could not start on " + host + ":" + port + ": " + e, e);
        }
    }

    /** A port free on {@code host} now (there is a small race with other processes; tests accept it). */
    public static int freePort(String host) {
        try (java.net.ServerSocket ss = new java.net.ServerSocket(0, 1, java.net.InetAddress.getByName(host))) {
            return ss.getLocalPort();
        } catch (IOException e) {
            throw new IllegalStateException("no free port on " + host + ": " + e.getMessage(), e);
        }
    }

    /** The port the simulator listens on. */
    public int port() {
        return port;
    }

    /**
     * Its corbaloc URL; over TLS {@code corbaloc:ssliop:1.2@host:port/ESGM} (GIOP 1.2 stated, see
     * {@link macs.ofai.learning.esgm.iiop.IiopTransport#giop12ForSsliop}).
     */
    public String corbaloc() {
        return "corbaloc:" + (tls ? "ssliop:1.2@" : ":") + host + ":" + port + "/" + OBJECT_KEY;
    }

    /** Stops serving: the port is closed and open connections are dropped. */
    @Override
    public void close() {
        // orb.shutdown(true) from inside a request can deadlock (recipes/jacorb.md): never called from one.
        orb.shutdown(true);
        orb.destroy();
        try {
            runner.join(5000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    // ------------------------------------------------------------------ command

    private static final CommandLine.Option HOST = CommandLine.Option.value("--host", "ADDRESS",
            "where it serves (default 127.0.0.1; elsewhere over --tls only)");
    private static final CommandLine.Option PORT = CommandLine.Option.value("--port", "N", "[0-9]{1,5}",
            "its port (default " + DEFAULT_PORT + ")");
    private static final CommandLine.Option SPEED = CommandLine.Option.value("--speed", "X", "[0-9]+(\\.[0-9]*)?",
            "times real time (default 1.0; 0 = all at once)");
    private static final CommandLine.Option OUTCOMES = CommandLine.Option.value("--outcomes", "BITS", "[01]+",
            "the lifting session's applications, 1 = a liftable object (default 10110010)");
    private static final CommandLine.Option SEED = CommandLine.Option.value("--seed", "N", "-?[0-9]{1,18}",
            "the session's random seed (default 1)");
    private static final CommandLine.Option SCRIPT = CommandLine.Option.value("--script", "FILE",
            "serve this simulation script instead of a lifting session");
    private static final CommandLine.Option WRITE_SCRIPT = CommandLine.Option.value("--write-script", "FILE",
            "write the script served to FILE");
    private static final CommandLine.Option NAMING = CommandLine.Option.value("--naming-service", "CORBALOC",
            "also bind it in this naming service (corbaloc::127.0.0.1:2809/NameService)");
    private static final CommandLine.Option NAME = CommandLine.Option.value("--name", "NAME",
            "its name there (default " + OBJECT_KEY + ")");
    private static final CommandLine.Option HISTORY = CommandLine.Option.value("--history", "N", "[0-9]{1,9}",
            "samples each stream keeps (default all)");
    private static final CommandLine.Option LOOP = CommandLine.Option.flag("--loop", "serve on after the script ends, until ENTER");
    private static final CommandLine.Option TLS = CommandLine.Option.value("--tls", "HOST_FOLDER",
            "serve over the deployment's TLS (this host's folder made by DeploymentCertificates)");
    private static final CommandLine.Option PLAIN = CommandLine.Option.flag("--plain-iiop-on-network",
            "serve plain IIOP on a --host that is not loopback (a closed lab network only)");
    /** The command, declared once: its parsing and usage come from here. */
    static final CommandLine COMMAND = new CommandLine("EsgmSimulator", List.of(HOST, PORT, SPEED, OUTCOMES, SEED, SCRIPT,
            WRITE_SCRIPT, NAMING, NAME, HISTORY, LOOP, TLS, PLAIN), List.of()).exclusive(TLS.name(), PLAIN.name());

    /** Runs the simulator as a command; see the class comment. */
    public static void main(String[] args) throws Exception {
        CommandLine.Parsed p = COMMAND.parseOrExit(args, usage());
        String host = p.value(HOST.name()).orElse("127.0.0.1");
        int port = Integer.parseInt(p.value(PORT.name()).orElse(Integer.toString(DEFAULT_PORT)));
        double speed = Double.parseDouble(p.value(SPEED.name()).orElse("1.0"));
        String outcomes = p.value(OUTCOMES.name()).orElse("10110010");
        long seed = Long.parseLong(p.value(SEED.name()).orElse("1"));
        Path script = p.value(SCRIPT.name()).map(Path::of).orElse(null);
        Path writeScript = p.value(WRITE_SCRIPT.name()).map(Path::of).orElse(null);
        String naming = p.value(NAMING.name()).orElse(null);
        String name = p.value(NAME.name()).orElse(OBJECT_KEY);
        int history = Integer.parseInt(p.value(HISTORY.name()).orElse("0"));
        boolean loop = p.has(LOOP.name());
        Path tlsFolder = p.value(TLS.name()).map(Path::of).orElse(null);
        boolean plainOnNetwork = p.has(PLAIN.name());
        SimulationScript s = script != null ? SimulationScript.read(script) : new LiftingSession().seed(seed)
                .script(parseOutcomes(outcomes));
        if (writeScript != null) {
            s.write(writeScript);
        }
        if (tlsFolder != null) {
            try {
                DeploymentTls.install(DeploymentTls.load(TlsSettings.fromFolder(tlsFolder)));
            } catch (TlsSetupException e) {
                fail("--tls " + tlsFolder + ": " + e.getMessage());
            }
        } else if (!java.net.InetAddress.getByName(host).isLoopbackAddress()) {
            if (!plainOnNetwork) {
                fail("--host " + host + " is not a loopback address: serve over TLS (--tls <host folder>, made by"
                        + " DeploymentCertificates), or give --plain-iiop-on-network on a closed lab network");
            }
            System.err.println("EsgmSimulator: WARNING: --plain-iiop-on-network: serving plain IIOP on " + host
                    + "; anyone who can reach it can read the streams. Use this on a closed lab network only.");
        }
        LongSupplier clock = clock(s.firstStamp(), speed);
        Transport transport = tlsFolder != null ? Transport.TLS : plainOnNetwork ? Transport.PLAIN_ON_NETWORK : Transport.PLAIN;
        try (EsgmSimulator sim = start(s, host, port, clock, history, naming, name, transport)) {
            System.out.println(sim.corbaloc());
            System.out.println("serving " + s.streams().size() + " streams, " + s.applications().size()
                    + " behaviour applications, script time " + s.firstStamp() + ".." + s.lastStamp()
                    + " ms at speed " + speed + (loop || speed <= 0 ? "; until ENTER" : "; until the script ends or ENTER"));
            System.out.flush();
            waitForEnd(s, clock, loop || speed <= 0);
        }
    }

    private static void waitForEnd(SimulationScript s, LongSupplier clock, boolean loop) throws InterruptedException {
        CountDownLatch done = new CountDownLatch(1);
        Thread stdin = new Thread(() -> {
            try {
                int c;
                while ((c = System.in.read()) >= 0) {
                    if (c == '\n') {
                        done.countDown();
                        return;
                    }
                }
                // End of input (started without a terminal): serve on until the script ends or a signal.
            } catch (IOException ignored) {
                // no usable input: the same
            }
        }, "stdin");
        stdin.setDaemon(true);
        stdin.start();
        long last = s.lastStamp();
        while (!done.await(100, java.util.concurrent.TimeUnit.MILLISECONDS)) {
            // Once the script is over, two more seconds of script time for late pullers.
            if (!loop && clock.getAsLong() >= last + 2000) {
                return;
            }
        }
    }

    static boolean[] parseOutcomes(String s) {
        try {
            return LiftingSession.parseOutcomes(s);
        } catch (IllegalArgumentException e) {
            fail(e.getMessage());
            return new boolean[0];
        }
    }

    private static void fail(String message) {
        System.err.println("EsgmSimulator: " + message);
        System.exit(2);
    }

    private static String usage() {
        return COMMAND.usage("usage: ", "       ") + "\n" + CommandLine.help(List.of(COMMAND));
    }
}
