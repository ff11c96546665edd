package macs.ofai.robot.esgm;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;

import macs.ofai.learning.command.CommandLine;
import macs.ofai.learning.esgm.simulator.EsgmSimulator;
import macs.ofai.learning.modules.management.DeploymentTls;
import macs.ofai.learning.modules.management.TlsSettings;
import macs.ofai.learning.modules.management.TlsSetupException;
import macs.ofai.robot.kurt2.Kurt2;
import macs.ofai.robot.kurt2.Kurt2Geometry;
import macs.ofai.robot.kurt2.behaviour.Behaviour;
import macs.ofai.robot.kurt2.behaviour.BehaviourRunner;
import macs.ofai.robot.kurt2.behaviour.ExplorationPolicy;
import macs.ofai.robot.kurt2.world.World;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The robot as a program: the Kurt2 exploring with its behaviours and its ESGM serving what it
 * senses, for the learning architecture's BehaviourMonitoringModuleESGM to record.
 *
 * <pre>
 * Kurt2Robot --world FILE [--interface vcan0] [--speed 20] [--seed 1] [--drives N] [--host 127.0.0.1]
 *            [--port 20571] [--history 100000] [--log-applications FILE]
 * Kurt2Robot --base can0 [--seed 1] [--drives N] [--host 127.0.0.1] [--port 20571] [--log-applications FILE]
 * </pre>
 * With {@code --world} the base is simulated in that world, in simulated time ({@link SimulatedRobot}):
 * board and driver over the in-process bus, or over the SocketCAN interface {@code --interface}; at
 * {@code --speed} times real time (0: as fast as the host can, never more than a minute of frames
 * ahead of a reader that is pulling). With {@code --base} it drives the real base on that interface
 * in real time. Either way it explores until {@code --drives} drive-forward applications have ended
 * (default: until stopped), then stands still and serves on until ENTER, end of input or SIGTERM.
 * It prints {@code ESGM <corbaloc>} once serving, and a line per 10 drive-forward applications;
 * {@code --log-applications} appends a line per application (behaviour, begin and end ms, result,
 * and with a world the ground truth and the true pose) to FILE.
 */
public final class Kurt2Robot {
    private static final Logger LOG = LoggerFactory.getLogger(Kurt2Robot.class);

    private Kurt2Robot() {
    }

    private static final String NUMBER = "[0-9]+(\\.[0-9]*)?";
    private static final CommandLine.Option WORLD = CommandLine.Option.value("--world", "FILE",
            "a simulated base in this world (kurt2-jni/worlds/*.world)");
    private static final CommandLine.Option INTERFACE = CommandLine.Option.value("--interface", "IF",
            "with --world: board and driver on two sockets of this CAN interface (vcan0), else in one process");
    private static final CommandLine.Option BASE = CommandLine.Option.value("--base", "IF",
            "the real Kurt2 base on this CAN interface (can0)");
    private static final CommandLine.Option SPEED = CommandLine.Option.value("--speed", "X", NUMBER,
            "with --world: times real time (default 20; 0 = as fast as the machine computes)");
    private static final CommandLine.Option SEED = CommandLine.Option.value("--seed", "N", "-?[0-9]{1,18}",
            "the exploration's random seed (default 1)");
    private static final CommandLine.Option DRIVES = CommandLine.Option.value("--drives", "N", "[0-9]{1,18}",
            "stop exploring after N drive-forward applications (default: never)");
    private static final CommandLine.Option HOST = CommandLine.Option.value("--host", "ADDRESS",
            "where the ESGM serves (default 127.0.0.1; elsewhere over --tls only)");
    private static final CommandLine.Option PORT = CommandLine.Option.value("--port", "N", "[0-9]{1,5}",
            "the ESGM's port (default " + RobotEsgmServer.DEFAULT_PORT + ")");
    private static final CommandLine.Option HISTORY = CommandLine.Option.value("--history", "N", "[0-9]{1,9}",
            "with --world: samples each stream keeps (default 100000)");
    private static final CommandLine.Option LOG_APPLICATIONS = CommandLine.Option.value("--log-applications", "FILE",
            "append a line per application (behaviour, times, result; with --world the truth and the true pose)");
    private static final CommandLine.Option TLS = CommandLine.Option.value("--tls", "HOST_FOLDER",
            "serve IIOP over the deployment's TLS (this host's folder made by bin/architecture certs)");
    private static final CommandLine.Option PLAIN = CommandLine.Option.flag("--plain-iiop-on-network",
            "serve plain IIOP on a --host that is not loopback (a closed lab network only)");
    /** The command, declared once: its parsing and usage come from here. */
    static final List<CommandLine> COMMANDS = List.of(
            new CommandLine("Kurt2Robot", List.of(WORLD.asRequired(), INTERFACE, SPEED, SEED, DRIVES, HOST, PORT, HISTORY,
                    LOG_APPLICATIONS, TLS, PLAIN), List.of()).exclusive(TLS.name(), PLAIN.name()),
            new CommandLine("Kurt2Robot", List.of(BASE.asRequired(), SEED, DRIVES, HOST, PORT, LOG_APPLICATIONS, TLS,
                    PLAIN), List.of()).exclusive(TLS.name(), PLAIN.name()));
    private static final CommandLine ANY = new CommandLine("Kurt2Robot", List.of(WORLD, INTERFACE, BASE, SPEED, SEED,
            DRIVES, HOST, PORT, HISTORY, LOG_APPLICATIONS, TLS, PLAIN), List.of()).exclusive(TLS.name(), PLAIN.name())
            .exclusive(WORLD.name(), BASE.name());

    /** Runs the robot; see the class comment. */
    public static void main(String[] args) throws Exception {
        CommandLine.Parsed p = ANY.parseOrExit(args, usage());
        Path world = p.value(WORLD.name()).map(Path::of).orElse(null);
        String iface = p.value(INTERFACE.name()).orElse(null);
        String base = p.value(BASE.name()).orElse(null);
        double speed = Double.parseDouble(p.value(SPEED.name()).orElse("20"));
        long seed = Long.parseLong(p.value(SEED.name()).orElse("1"));
        long drives = Long.parseLong(p.value(DRIVES.name()).orElse(Long.toString(Long.MAX_VALUE)));
        String host = p.value(HOST.name()).orElse("127.0.0.1");
        int port = Integer.parseInt(p.value(PORT.name()).orElse(Integer.toString(RobotEsgmServer.DEFAULT_PORT)));
        int history = Integer.parseInt(p.value(HISTORY.name()).orElse("100000"));
        Path log = p.value(LOG_APPLICATIONS.name()).map(Path::of).orElse(null);
        Path tlsFolder = p.value(TLS.name()).map(Path::of).orElse(null);
        boolean plainOnNetwork = p.has(PLAIN.name());
        if (base != null) {
            for (CommandLine.Option o : List.of(INTERFACE, SPEED, HISTORY)) {
                if (p.has(o.name())) {
                    fail(o.name() + " goes with --world, not with --base");
                }
            }
        }
        if ((world == null) == (base == null)) {
            fail("give either --world FILE (a simulated base) or --base INTERFACE (the real one)");
        }
        transport = transport(host, tlsFolder, plainOnNetwork);
        try (PrintWriter out = log == null ? null : new PrintWriter(Files.newBufferedWriter(log, StandardCharsets.UTF_8,
                StandardOpenOption.CREATE, StandardOpenOption.APPEND), true)) {
            if (world != null) {
                simulated(World.read(world), iface, speed, seed, drives, host, port, history, out);
            } else {
                real(base, seed, drives, host, port, out);
            }
        }
    }

    /** How the ESGM serves; the deployment's TLS is installed here where {@code --tls} names a host folder. */
    private static EsgmSimulator.Transport transport;

    private static EsgmSimulator.Transport transport(String host, Path tlsFolder, boolean plainOnNetwork) {
        if (tlsFolder != null && plainOnNetwork) {
            fail("--tls and --plain-iiop-on-network exclude each other");
        }
        if (tlsFolder != null) {
            try {
                DeploymentTls.install(DeploymentTls.load(TlsSettings.fromFolder(tlsFolder)));
            } catch (TlsSetupException e) {
                fail("--tls " + tlsFolder + ": " + e.getMessage());
            }
            return EsgmSimulator.Transport.TLS;
        }
        boolean loopback;
        try {
            loopback = java.net.InetAddress.getByName(host).isLoopbackAddress();
        } catch (java.net.UnknownHostException e) {
            fail("--host " + host + ": unknown host");
            return null;
        }
        if (loopback) {
            return EsgmSimulator.Transport.PLAIN;
        }
        if (!plainOnNetwork) {
            fail("--host " + host + " is not a loopback address: serve the ESGM over TLS (--tls <host folder>, made by"
                    + " bin/architecture certs), or give --plain-iiop-on-network on a closed lab network");
        }
        System.err.println("Kurt2Robot: WARNING: --plain-iiop-on-network: serving every sensor stream in plain IIOP on "
                + host + "; anyone who can reach it can read them. Use this on a closed lab network only.");
        return EsgmSimulator.Transport.PLAIN_ON_NETWORK;
    }

    private static void simulated(World world, String iface, double speed, long seed, long drives, String host, int port,
            int history, PrintWriter out) throws Exception {
        try (SimulatedRobot robot = (iface == null
                ? SimulatedRobot.inProcess(world, seed, history, System.currentTimeMillis())
                : SimulatedRobot.onInterface(iface, world, seed, history, System.currentTimeMillis())).maxBacklog(3000);
                RobotEsgmServer server = RobotEsgmServer.start(robot.esgm(), host, port, transport)) {
            announce(server, "simulated in " + world.name() + (iface == null ? "" : " over " + iface) + " at speed " + speed);
            robot.runner().addListener(a -> report(a, out, robot));
            CountDownLatch stop = stopSignal();
            robot.run(() -> robot.applied(Behaviour.DriveForward.NAME) >= drives || stop.getCount() == 0, Long.MAX_VALUE / 4,
                    speed);
            if (stop.getCount() > 0) {
                LOG.info("Kurt2Robot: {} drive-forward applications done; the base stands, the ESGM serves on", drives);
                // The last post-application phase, then the ESGM keeps serving what it holds.
                robot.runFor(5000, speed);
                stop.await();
            }
        }
    }

    private static void real(String iface, long seed, long drives, String host, int port, PrintWriter out)
            throws Exception {
        try (Kurt2 kurt2 = Kurt2.open(iface, Kurt2Geometry.INDOOR)) {
            BehaviourRunner runner = new BehaviourRunner(kurt2);
            ExplorationPolicy policy = new ExplorationPolicy(runner, ExplorationPolicy.Settings.DEFAULT, seed);
            RobotEsgm esgm = new RobotEsgm(kurt2, runner, 100_000);
            long[] done = {0};
            runner.addListener(a -> {
                report(a, out, null);
                if (a.behaviour() instanceof Behaviour.DriveForward) {
                    done[0]++;
                }
            });
            ScheduledExecutorService control = Executors.newSingleThreadScheduledExecutor(r -> {
                Thread t = new Thread(r, "kurt2-robot-control");
                t.setDaemon(true);
                return t;
            });
            long[] last = {Long.MIN_VALUE};
            control.scheduleAtFixedRate(() -> {
                try {
                    runner.update();
                    if (done[0] < drives) {
                        policy.update();
                    }
                    long now = kurt2.clock().millis();
                    if (now > last[0]) {
                        esgm.sample(now);
                        last[0] = now;
                    }
                } catch (RuntimeException e) {
                    LOG.error("Kurt2Robot: control step failed: {}", e.toString());
                }
            }, 0, BehaviourRunner.CONTROL_PERIOD_MS, TimeUnit.MILLISECONDS);
            try (RobotEsgmServer server = RobotEsgmServer.start(esgm, host, port, transport)) {
                announce(server, "the base on " + iface + " in real time");
                stopSignal().await();
            } finally {
                control.shutdownNow();
            }
        }
    }

    private static void announce(RobotEsgmServer server, String what) {
        System.out.println("ESGM " + server.corbaloc());
        System.out.flush();
        LOG.info("Kurt2Robot: {}; ESGM at {}", what, server.corbaloc());
    }

    private static void report(BehaviourRunner.Application a, PrintWriter out, SimulatedRobot robot) {
        SimulatedRobot.Applied applied = null;
        if (robot != null) {
            var all = robot.applied();
            SimulatedRobot.Applied last = all.isEmpty() ? null : all.get(all.size() - 1);
            if (last != null && last.application() == a) {
                applied = last;
            }
        }
        if (out != null) {
            out.println(ApplicationLog.line(a, applied));
        }
        if (a.behaviour() instanceof Behaviour.DriveForward && robot != null) {
            long n = robot.applied(Behaviour.DriveForward.NAME);
            if (n % 10 == 0) {
                LOG.info("Kurt2Robot: {} drive-forward applications; coverage: {}", n, robot.driveCoverage().summary());
            }
        }
    }

    /** Counts down on ENTER, end of input with a terminal, or SIGTERM (the shutdown hook). */
    private static CountDownLatch stopSignal() {
        CountDownLatch stop = new CountDownLatch(1);
        Runtime.getRuntime().addShutdownHook(new Thread(stop::countDown, "kurt2-robot-stop"));
        Thread stdin = new Thread(() -> {
            try {
                int c;
                while ((c = System.in.read()) >= 0) {
                    if (c == '\n') {
                        stop.countDown();
                        return;
                    }
                }
                if (System.console() != null) {
                    stop.countDown();
                }
            } catch (IOException e) {
                // no usable input: wait for the signal
            }
        }, "kurt2-robot-stdin");
        stdin.setDaemon(true);
        stdin.start();
        return stop;
    }

    private static void fail(String message) {
        System.err.println("Kurt2Robot: " + message + "\n" + usage());
        System.exit(2);
    }

    private static String usage() {
        return COMMANDS.get(0).usage("usage: ", "                  ") + "\n"
                + COMMANDS.get(1).usage("       ", "                  ") + "\n"
                + CommandLine.help(COMMANDS) + "\n"
                + "  On a --host that is not loopback the ESGM serves over the deployment's TLS only (--tls), or plain\n"
                + "  with --plain-iiop-on-network.";
    }
}
