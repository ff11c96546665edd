package macs.ofai.robot.esgm;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryNotEmptyException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.rmi.registry.Registry;
import java.rmi.server.UnicastRemoteObject;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.stream.Stream;

import macs.ofai.learning.command.CommandLine;
import macs.ofai.learning.esgm.BehaviourMonitoringModuleESGM;
import macs.ofai.learning.esgm.simulator.EsgmSimulator;
import macs.ofai.learning.modules.ApplicationSpacesModule;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.robot.kurt2.behaviour.Behaviour;
import macs.ofai.robot.kurt2.behaviour.Coverage;
import macs.ofai.robot.kurt2.world.World;
import macs.ofai.robot.kurt2.world.WorldFileException;
import macs.ofai.tools.ParameterProvider;
import macs.ofai.tools.SerialFilter;

/**
 * Records a simulated Kurt2's exploration as the deployment kurt2-sim records it, in one process
 * and as fast as the host computes it: the robot in simulated time, its ESGM over IIOP on
 * loopback, the BehaviourMonitoringModuleESGM storing every application into an
 * ApplicationSpacesModule over RMI on loopback (the parameters of
 * {@code config/BehaviourMonitoringModuleESGMKurt2.xml}). A recording is what {@code bin/affordances
 * evaluate} trains on or tests on.
 *
 * <pre>
 * Kurt2Record --world FILE --out DIR [--seed 1] [--drives 300] [--start X Y DEG]
 * </pre>
 * DIR must not exist (or be an empty folder); it appears whole when the recording is done:
 * {@code DIR/kurt2} the ApplicationSpacesModule (module ID {@code kurt2}, a space per behaviour),
 * {@code DIR/applications.tsv} the application log ({@link ApplicationLog}: the ground truth of each
 * application), {@code DIR/recording.txt} what made it (world, seed, start, drives, coverage).
 * The same world, seed and start give the same recording.
 */
public final class Kurt2Record {
    /** The stamps of a recording start here (ms of the driver's clock), so that a recording repeats. */
    public static final long ORIGIN_MILLIS = 1_800_000_000_000L;

    private Kurt2Record() {
    }

    /** What to record; {@code start} is x, y (m) and the heading in radians (the command line takes degrees), or null. */
    public record Settings(Path world, Path out, long seed, int drives, double[] start) {
    }

    public static void main(String[] args) throws Exception {
        SerialFilter.install();
        Settings s;
        try {
            s = parse(args);
        } catch (IllegalArgumentException e) {
            System.err.println("Kurt2Record: " + e.getMessage() + "\n" + usage());
            System.exit(2);
            return;
        }
        if (s == null) {
            System.out.println(usage());
            return;
        }
        try {
            Summary r = record(s);
            System.out.println("Kurt2Record: " + r.text());
        } catch (WorldFileException | IllegalStateException | IOException e) {
            System.err.println("Kurt2Record: " + e.getMessage());
            System.exit(1);
        } catch (IllegalArgumentException e) { // a start inside something
            System.err.println("Kurt2Record: " + e.getMessage());
            System.exit(2);
        }
    }

    private static final String NUMBER = "-?[0-9]+(\\.[0-9]*)?([eE][-+]?[0-9]+)?";
    private static final CommandLine.Option WORLD = CommandLine.Option.value("--world", "FILE",
            "the world (kurt2-jni/worlds/*.world)").asRequired();
    private static final CommandLine.Option OUT = CommandLine.Option.value("--out", "DIR",
            "where the recording goes: a new (or empty) folder, written whole or not at all").asRequired();
    private static final CommandLine.Option SEED = CommandLine.Option.value("--seed", "N", "-?[0-9]{1,18}",
            "the exploration's random seed (default 1)");
    private static final CommandLine.Option DRIVES = CommandLine.Option.value("--drives", "N", "[0-9]{1,6}",
            "how many drive-forward applications to record, 1..100000 (default 300)");
    private static final CommandLine.Option START = CommandLine.Option.values("--start", List.of("X", "Y", "DEG"), NUMBER,
            "the start pose: metres and heading in degrees (default: the world's start)");
    /** The command, declared once: its parsing and usage come from here. */
    static final CommandLine COMMAND = new CommandLine("Kurt2Record", List.of(WORLD, OUT, SEED, DRIVES, START), List.of());

    static String usage() {
        return COMMAND.usage("usage: ", "         ") + "\n" + CommandLine.help(List.of(COMMAND));
    }

    /** Parses the command line; null for --help. */
    static Settings parse(String[] args) {
        CommandLine.Parsed p;
        try {
            p = COMMAND.parse(List.of(args));
        } catch (CommandLine.UsageException e) {
            throw new IllegalArgumentException(e.getMessage().replaceFirst("^Kurt2Record: ", ""));
        }
        if (p.help()) {
            return null;
        }
        int drives = Integer.parseInt(p.value(DRIVES.name()).orElse("300"));
        if (drives < 1 || drives > 100_000) {
            throw new IllegalArgumentException("--drives takes a whole number 1..100000, not " + drives);
        }
        double[] start = null;
        if (p.has(START.name())) {
            List<String> v = p.values(START.name());
            start = new double[] {Double.parseDouble(v.get(0)), Double.parseDouble(v.get(1)),
                Math.toRadians(Double.parseDouble(v.get(2)))};
        }
        return new Settings(Path.of(p.value(WORLD.name()).orElseThrow()), Path.of(p.value(OUT.name()).orElseThrow()),
                Long.parseLong(p.value(SEED.name()).orElse("1")), drives, start);
    }

    /** What was recorded. */
    public record Summary(Path out, long applications, long drives, long escapes, String coverage, double seconds,
            double simulatedSeconds) {
        public String text() {
            return String.format(Locale.ROOT, "%s: %d applications, %d of drive-forward, %d escapes; drive-forward "
                    + "coverage: %s; %.0f s simulated in %.0f s", out, applications, drives, escapes, coverage,
                    simulatedSeconds, seconds);
        }
    }

    /**
     * Records {@code s}.
     *
     * @throws IllegalArgumentException where the base would start inside a wall or an object
     * @throws IOException           where DIR exists and is not an empty folder, or cannot be written
     * @throws IllegalStateException where the robot or the monitor fails (the message says which)
     */
    public static Summary record(Settings s) throws Exception {
        World world = World.read(s.world());
        if (s.start() != null) {
            world = world.withStart(s.start()[0], s.start()[1], s.start()[2]);
        }
        var hull = macs.ofai.robot.kurt2.world.Kurt2Body.hull(world.startX(), world.startY(), world.startHeading());
        var fixed = world.fixedOverlap(hull);
        var box = world.boxOverlap(hull, null);
        if (fixed != null || box != null) {
            throw new IllegalArgumentException(String.format(Locale.ROOT, "--start %.2f %.2f %.0f: the base would stand in %s"
                    + " (%s)", world.startX(), world.startY(), Math.toDegrees(world.startHeading()),
                    fixed != null ? fixed.name() : "box " + box.name(), s.world()));
        }
        Path out = s.out().toAbsolutePath().normalize();
        if (Files.exists(out)) {
            try (Stream<Path> l = Files.list(out)) {
                if (l.findAny().isPresent()) {
                    throw new IOException(out + " exists and is not empty: a recording goes into a new folder");
                }
            } catch (java.nio.file.NotDirectoryException e) {
                throw new IOException(out + " exists and is not a folder");
            }
        }
        Files.createDirectories(out.getParent());
        Path staging = Files.createTempDirectory(out.getParent(), "." + out.getFileName() + ".partial-");
        try {
            Summary r = recordInto(world, s, staging, out);
            try {
                Files.deleteIfExists(out); // an empty folder only (checked above)
            } catch (DirectoryNotEmptyException e) {
                throw new IOException(out + " was filled while recording: the recording stays in " + staging);
            }
            macs.ofai.learning.io.AtomicFile.move(staging, out);
            return r;
        } catch (Exception | Error e) {
            deleteTree(staging);
            throw e;
        }
    }

    private static Summary recordInto(World world, Settings s, Path staging, Path out) throws Exception {
        long wall0 = System.nanoTime();
        int port = EsgmSimulator.freePort("127.0.0.1");
        Registry registry = RmiEndpoints.createRegistry(new RmiEndpoints.RegistryAddress("127.0.0.1", port));
        ApplicationSpacesModule asm = new ApplicationSpacesModule(ParameterProvider.of(Map.of("ID", "kurt2",
                "ModuleLocationWriter", staging.resolve("kurt2").toString(), "MediatypeWriter", "filesystem",
                "ApplicationSpacesModuleWriterPackage", "DEFAULT"), "ApplicationSpacesModule"));
        List<String> log = new ArrayList<>();
        Coverage coverage = new Coverage();
        long applications;
        long escapes;
        long unstored;
        long simulated;
        try {
            registry.rebind("ApplicationSpacesModule", RmiEndpoints.export(asm, "127.0.0.1"));
            try (SimulatedRobot robot = SimulatedRobot.inProcess(world, s.seed(), 60_000, ORIGIN_MILLIS).maxBacklog(3_000);
                    RobotEsgmServer server = RobotEsgmServer.start(robot.esgm(), "127.0.0.1", 0)) {
                BehaviourMonitoringModuleESGM monitor = new BehaviourMonitoringModuleESGM(ParameterProvider.of(
                        monitorParameters(server.corbaloc(), "//127.0.0.1:" + port + "/ApplicationSpacesModule"),
                        "BehaviourMonitoringModule"));
                try {
                    if (!robot.run(() -> robot.applied(Behaviour.DriveForward.NAME) >= s.drives(), 48 * 3600_000L, 0)) {
                        throw new IllegalStateException("the robot did not apply drive-forward " + s.drives()
                                + " times in 48 h of simulated time");
                    }
                    robot.runFor(3000, 0); // the last post-application phase
                    long expected = robot.applied().size();
                    // until every application is stored, or none was for 20 s (an application too short
                    // for the monitor to see, a stall of a few frames, is not stored: said in recording.txt)
                    long last = stored(asm);
                    long quietSince = System.currentTimeMillis();
                    while (last < expected && System.currentTimeMillis() - quietSince < 20_000) {
                        Thread.sleep(50);
                        long now = stored(asm);
                        if (now != last) {
                            last = now;
                            quietSince = System.currentTimeMillis();
                        }
                    }
                    unstored = expected - stored(asm);
                    if (stored(asm) < robot.applied(Behaviour.DriveForward.NAME) / 2) {
                        throw new IllegalStateException("the monitor stored " + stored(asm) + " of " + expected
                                + " applications: " + monitor.getWarnings());
                    }
                } finally {
                    monitor.stopModule();
                }
                for (SimulatedRobot.Applied a : robot.applied()) {
                    log.add(ApplicationLog.line(a.application(), a));
                    if (a.application().behaviour() instanceof Behaviour.DriveForward && a.truePose() != null) {
                        coverage.add(a.truePose().x(), a.truePose().y());
                    }
                }
                applications = robot.applied().size();
                escapes = robot.policy().escapes();
                simulated = robot.loop().steps() * macs.ofai.robot.kurt2.Kurt2Lockstep.PERIOD_MS;
            }
        } finally {
            UnicastRemoteObject.unexportObject(asm, true);
            asm.stopModule();
            UnicastRemoteObject.unexportObject(registry, true);
        }
        Files.write(staging.resolve("applications.tsv"), log, StandardCharsets.UTF_8);
        Summary r = new Summary(out, applications, coverage.total(), escapes, coverage.summary(),
                (System.nanoTime() - wall0) / 1e9, simulated / 1000.0);
        Files.writeString(staging.resolve("recording.txt"), String.format(Locale.ROOT,
                "world %s%nseed %d%nstart %.3f %.3f %.1f%ndrives %d%napplications %d%nnot stored %d%nescapes %d%n"
                        + "coverage %s%n",
                s.world(), s.seed(), world.startX(), world.startY(), Math.toDegrees(world.startHeading()), s.drives(),
                applications, unstored, escapes, coverage.summary()), StandardCharsets.UTF_8);
        return r;
    }

    /**
     * The BehaviourMonitoringModuleESGM's parameters for a recording of the robot whose ESGM is at
     * {@code esgm} into the ApplicationSpacesModule at {@code asmUrl}: those of
     * {@code config/BehaviourMonitoringModuleESGMKurt2.xml}, from the oldest frame on.
     */
    public static Map<String, String> monitorParameters(String esgm, String asmUrl) {
        Map<String, String> p = new HashMap<>();
        p.put("ESGM", esgm);
        p.put("ApplicationSpacesModuleInterface", asmUrl);
        p.put("PreApplicationLength", "1000");
        p.put("PostApplicationLength", "1000");
        p.put("PullInterval", "20");
        p.put("StartAt", "OLDEST");
        return p;
    }

    private static long stored(ApplicationSpacesModule asm) {
        long n = 0;
        for (String id : asm.getApplicationSpaceIDs()) {
            n += asm.getNumberOfTrajectorySets(id);
        }
        return n;
    }

    private static void deleteTree(Path p) {
        try (Stream<Path> w = Files.walk(p)) {
            for (Path q : w.sorted(Comparator.reverseOrder()).toList()) {
                Files.deleteIfExists(q);
            }
        } catch (IOException e) {
            System.err.println("Kurt2Record: could not remove " + p + ": " + e.getMessage());
        }
    }
}
