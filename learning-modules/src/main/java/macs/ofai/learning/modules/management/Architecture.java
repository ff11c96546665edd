package macs.ofai.learning.modules.management;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.rmi.NotBoundException;
import java.rmi.RemoteException;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.command.CommandLine;
import macs.ofai.tools.Json;
import macs.ofai.tools.SerialFilter;

/**
 * The learning architecture as one operable system (DESIGN 9), behind {@code bin/architecture}:
 *
 * <pre>
 * architecture up     &lt;deployment.xml&gt; [--host NAME] [--tls FOLDER]
 *                                                         start (one host's part of) it, watch it, stay in the foreground
 * architecture down   &lt;deployment.xml&gt;                 stop the one running (from another shell)
 * architecture status &lt;deployment.xml&gt; [--json] [--until &lt;space&gt;] [--timeout S]
 *                                                         ask every module (after the space's affordances are stored)
 * architecture add    &lt;deployment.xml&gt; [--to //host/ID] [--wait S] [--new-space] &lt;ApplicationSpace&gt; &lt;folder&gt;
 *                                                         feed TrajectorySets to its ApplicationSpacesModule
 *                                                         (a space it does not hold, beside others: --new-space)
 * </pre>
 *
 * <p>Across hosts, {@code up --host NAME} starts the processes of one host (each host runs its own
 * part and its own registry; they find each other by the URLs in their configs), over TLS with the
 * host's certificate folder ({@code --tls}, by default {@code var/certs/<deployment>/<host>} as
 * {@code bin/architecture certs} makes it); {@code status} and {@code add} take {@code --tls} too.
 *
 * <p>{@code up} starts the registry and the deployment's processes in dependency order
 * ({@link Supervisor}), prints a status table, and stops everything in reverse order on ENTER,
 * Ctrl-C, SIGTERM or {@code down}. Exit status: 0 success, 1 a bad deployment or config file (the
 * message names file and line), 2 wrong usage, 3 a failure at run time (a process that did not
 * come up, a module that does not answer), 4 some TrajectorySets of {@code add} did not read or were
 * refused (the others were added).
 */
public final class Architecture {

    static final int OK = 0;
    static final int CONFIG_ERROR = 1;
    static final int USAGE = 2;
    static final int RUNTIME_ERROR = 3;
    static final int SOME_FAILED = 4;

    private static final CommandLine.Option HOST = CommandLine.Option.value("--host", "NAME",
            "one host's part of a deployment across hosts (a Host of the deployment file)");
    private static final CommandLine.Option TLS = CommandLine.Option.value("--tls", "FOLDER",
            "a host's certificate folder (bin/architecture certs), for a deployment across hosts");
    private static final CommandLine.Option JSON = CommandLine.Option.flag("--json", "the report as JSON");
    private static final CommandLine.Option UNTIL = CommandLine.Option.value("--until", "<ApplicationSpace>",
            "first wait for a whole learning round of that space");
    private static final CommandLine.Option TIMEOUT = CommandLine.Option.value("--timeout", "S", "[0-9]{1,6}",
            "how long --until waits at most, in seconds (default 300)");
    private static final CommandLine.Option TO = CommandLine.Option.value("--to", "//host/ID",
            "the ApplicationSpacesModule to feed (default: the deployment's)");
    private static final CommandLine.Option WAIT = CommandLine.Option.value("--wait", "S", "[0-9]{1,6}",
            "how long to wait for the module to answer, in seconds (default 120)");
    private static final CommandLine.Option NEW_SPACE = CommandLine.Option.flag("--new-space",
            "create the ApplicationSpace where the module holds others but not it");
    private static final CommandLine.Option OUT = CommandLine.Option.value("--out", "DIR",
            "where the certificates go (default var/certs/<deployment>)");

    /** The deployment file, first where given (bin/architecture gives it always). */
    private static final CommandLine.Argument DEPLOYMENT = CommandLine.Argument.leading("<deployment.xml>", ".*\\.xml");
    /** Where the deployment file is not given: relative to the project folder. */
    static final String DEFAULT_DEPLOYMENT = "config/deployments/learning.xml";

    /** The commands, declared once: their parsing and the usage text come from here. */
    static final List<CommandLine> COMMANDS = List.of(
            new CommandLine("up", List.of(HOST, TLS), List.of(DEPLOYMENT)),
            new CommandLine("down", List.of(HOST, TLS), List.of(DEPLOYMENT)),
            new CommandLine("status", List.of(HOST, JSON, UNTIL, TIMEOUT, TLS), List.of(DEPLOYMENT)),
            new CommandLine("add", List.of(TO, WAIT, NEW_SPACE, TLS), List.of(DEPLOYMENT,
                    CommandLine.Argument.of("<ApplicationSpace>"), CommandLine.Argument.of("<folder>"))),
            // run by bin/architecture through DeploymentCertificates; listed here for the usage
            new CommandLine("certs", List.of(OUT), List.of(DEPLOYMENT)));

    private static final String USAGE_TEXT = usageText();

    private static String usageText() {
        StringBuilder b = new StringBuilder();
        for (CommandLine c : COMMANDS) {
            b.append(c.usage(b.length() == 0 ? "usage: architecture " : "       architecture ",
                    "                               ")).append('\n');
        }
        return b.append("<deployment.xml>: " + DEFAULT_DEPLOYMENT + " where not given\n")
                .append(CommandLine.help(COMMANDS)).toString();
    }

    private Architecture() {
    }

    public static void main(String[] args) {
        SerialFilter.install();
        System.exit(run(args, System.in, System.out, System.err, System.console() != null));
    }

    /** Runs as {@link #main} does and returns the exit status. */
    static int run(String[] args, InputStream in, PrintStream out, PrintStream err, boolean terminal) {
        if (args.length == 0 || args[0].equals("-h") || args[0].equals("--help")) {
            (args.length == 0 ? err : out).println(USAGE_TEXT);
            return args.length == 0 ? USAGE : OK;
        }
        List<String> rest = new ArrayList<>(List.of(args).subList(1, args.length));
        String command = args[0];
        CommandLine declared = COMMANDS.stream().filter(c -> c.name().equals(command) && !command.equals("certs"))
                .findFirst().orElse(null);
        if (declared == null) {
            err.println("architecture: unknown command '" + command + "'\n" + USAGE_TEXT);
            return USAGE;
        }
        CommandLine.Parsed given;
        try {
            given = declared.parse(rest);
        } catch (CommandLine.UsageException e) {
            err.println(e.getMessage() + "\n" + USAGE_TEXT);
            return USAGE;
        }
        if (given.help()) {
            out.println(USAGE_TEXT);
            return OK;
        }
        String home = System.getProperty("macs.home");
        String file = given.argument(DEPLOYMENT.name())
                .orElse((home == null ? Path.of(DEFAULT_DEPLOYMENT) : Path.of(home, DEFAULT_DEPLOYMENT)).toString());
        Deployment d;
        try {
            d = DeploymentReader.read(Path.of(file));
        } catch (ModuleConfigException e) {
            err.println(e.getMessage());
            return CONFIG_ERROR;
        }
        Path tls = given.value(TLS.name()).map(Path::of).orElse(null);
        String host = given.value(HOST.name()).orElse(null);
        if (host != null) {
            if (!d.hosts().containsKey(host)) {
                err.println(d.file() + ": no host '" + host + "' (hosts: " + d.hosts().keySet() + ")");
                return CONFIG_ERROR;
            }
            Path folder = DeploymentCertificates.defaultFolder(d).resolve(host);
            if (tls == null && command.equals("up") && java.nio.file.Files.isDirectory(folder)) {
                tls = folder;
            }
        }
        if (tls != null) {
            try {
                DeploymentTls.install(DeploymentTls.load(TlsSettings.fromFolder(tls)));
            } catch (TlsSetupException e) {
                err.println("--tls " + tls + ": " + e.getMessage());
                return CONFIG_ERROR;
            }
        }
        return switch (command) {
            case "up" -> up(d, host, tls, in, out, err);
            case "down" -> down(d, host, out, err);
            case "status" -> status(d, given, host, out, err);
            default -> add(d, given, out, err, terminal);
        };
    }

    private static int up(Deployment d, String host, Path tls, InputStream in, PrintStream out, PrintStream err) {
        String hostOption = host;
        if (tls == null) {
            for (RmiEndpoints.RegistryAddress a : d.registriesOn(host)) {
                if (!RmiEndpoints.isLoopback(a.host())) {
                    err.println(d.file() + ": host " + host + " binds at " + a + ", which is not loopback: it needs its"
                            + " TLS folder (bin/architecture certs " + d.file() + " makes "
                            + DeploymentCertificates.defaultFolder(d).resolve(String.valueOf(host)) + "; or give --tls)");
                    return CONFIG_ERROR;
                }
            }
        }
        Supervisor s = new Supervisor(d, host, tls, Supervisor.Launch.ofThisJvm(), out);
        out.println("starting deployment " + d.name() + " (" + d.file() + ")" + (host == null ? "" : " on host " + host)
                + "; logs in " + s.runLogs() + " (" + Supervisor.logsOf(d, host).resolve("latest") + ")");
        CountDownLatch stopped = new CountDownLatch(1);
        Thread hook = new Thread(() -> {
            s.stop();
            stopped.countDown();
        }, "architecture-stop");
        Runtime.getRuntime().addShutdownHook(hook);
        try {
            s.start();
        } catch (Supervisor.StartException | IOException e) {
            err.println("up failed: " + e.getMessage());
            removeHook(hook);
            return RUNTIME_ERROR;
        }
        out.println();
        out.print(StatusReport.text(StatusReport.collect(d, Supervisor.readState(d, hostOption))));
        out.println("\ndeployment " + d.name() + " is up; ENTER, Ctrl-C or `bin/architecture down " + d.file()
                + (host == null ? "" : " --host " + host) + "` stops it");
        out.flush();
        waitForEnter(in);
        removeHook(hook);
        s.stop();
        out.println("deployment " + d.name() + " stopped");
        return OK;
    }

    private static void removeHook(Thread hook) {
        try {
            Runtime.getRuntime().removeShutdownHook(hook);
        } catch (IllegalStateException e) {
            // shutting down already: the hook stops the deployment
        }
    }

    /** Blocks until a line is read; where input ends (no console), until the JVM is told to stop. */
    private static void waitForEnter(InputStream in) {
        try {
            BufferedReader r = new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8));
            if (r.readLine() != null) {
                return;
            }
        } catch (IOException e) {
            // no usable console: wait for a signal
        }
        try {
            new CountDownLatch(1).await();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private static int down(Deployment d, String hostOption, PrintStream out, PrintStream err) {
        SupervisorState state = Supervisor.readState(d, hostOption);
        Long pid = state == null ? null : state.pid();
        ProcessHandle up = pid == null ? null : ProcessHandle.of(pid).orElse(null);
        if (up == null || !up.isAlive()) {
            out.println("deployment " + d.name() + " is not up");
            return OK;
        }
        out.println("stopping deployment " + d.name() + " (supervisor process " + pid + ")");
        up.destroy();
        try {
            up.onExit().get(10, TimeUnit.MINUTES);
        } catch (Exception e) {
            err.println("the supervisor (process " + pid + ") did not end within 10 minutes: " + e);
            return RUNTIME_ERROR;
        }
        out.println("deployment " + d.name() + " stopped");
        return OK;
    }

    private static int status(Deployment d, CommandLine.Parsed given, String hostOption, PrintStream out,
            PrintStream err) {
        boolean json = given.has(JSON.name());
        String until = given.value(UNTIL.name()).orElse(null);
        long timeout = given.value(TIMEOUT.name()).map(Long::parseLong).orElse(300L);
        if (DeploymentTls.installed().isEmpty()) {
            // a deployment across hosts answers only over TLS: without a certificate every module looks down
            List<String> remote = d.modules().stream().map(d::registryOf).filter(a -> !RmiEndpoints.isLoopback(a.host()))
                    .map(Object::toString).distinct().toList();
            if (!remote.isEmpty()) {
                err.println("note: the modules at " + String.join(", ", remote) + " speak TLS only: without a"
                        + " certificate they answer nothing and show as down here; give --tls <host folder> (made by"
                        + " bin/architecture certs " + d.file() + ", e.g. " + DeploymentCertificates.defaultFolder(d)
                        .resolve("<host>") + ")");
            }
        }
        Map<String, Object> report = StatusReport.collect(d, Supervisor.readState(d, hostOption));
        if (until != null) {
            long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(timeout);
            while (!StatusReport.learned(report, until)) {
                if (System.nanoTime() > end) {
                    out.print(json ? Json.write(report) : StatusReport.text(report));
                    err.println("the affordances of '" + until + "' are not in the repository after " + timeout + " s");
                    return RUNTIME_ERROR;
                }
                sleep(500);
                report = StatusReport.collect(d, Supervisor.readState(d, hostOption));
            }
        }
        out.print(json ? Json.write(report) : StatusReport.text(report));
        out.flush();
        return OK;
    }

    private static void sleep(long millis) {
        try {
            Thread.sleep(millis);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private static int add(Deployment d, CommandLine.Parsed given, PrintStream out, PrintStream err, boolean terminal) {
        RmiEndpoints.ModuleURL to = null;
        if (given.has(TO.name())) {
            try {
                to = RmiEndpoints.ModuleURL.parse(given.value(TO.name()).get());
            } catch (IllegalArgumentException e) {
                err.println("--to: " + e.getMessage());
                return USAGE;
            }
        }
        long wait = given.value(WAIT.name()).map(Long::parseLong).orElse(120L);
        boolean newSpace = given.has(NEW_SPACE.name());
        String space = given.argument("<ApplicationSpace>").orElseThrow();
        Path folder = Path.of(given.argument("<folder>").orElseThrow());
        if (to == null) {
            var asm = d.moduleOfType("macs.ofai.learning.modules.ApplicationSpacesModule");
            if (asm.isEmpty()) {
                err.println(d.file() + ": the deployment has no ApplicationSpacesModule; name one with --to //host/ID");
                return USAGE;
            }
            to = d.urlOf(asm.get().id());
        }
        List<Path> sets;
        try {
            sets = SetFeeder.setFolders(folder, space);
        } catch (IOException | IllegalArgumentException e) {
            err.println(e.getMessage());
            return CONFIG_ERROR;
        }
        ApplicationSpacesModuleInterface module = null;
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(wait);
        boolean said = false;
        while (module == null) {
            try {
                module = to.lookup(ApplicationSpacesModuleInterface.class);
            } catch (RemoteException | NotBoundException e) {
                if (System.nanoTime() > end) {
                    err.println("no ApplicationSpacesModule answers at " + to + " after " + wait
                            + " s (is the deployment up? bin/architecture up " + d.file() + "): " + e.getMessage());
                    return RUNTIME_ERROR;
                }
                if (!said) {
                    out.println("waiting for the ApplicationSpacesModule at " + to + " (at most " + wait + " s)");
                    said = true;
                }
                sleep(500);
            }
        }
        // a space that does not exist beside others is most likely a typo ("Acton A"): asked for, not made
        try {
            java.util.Set<String> spaces = module.getApplicationSpaceIDs();
            String wanted = java.text.Normalizer.normalize(space, java.text.Normalizer.Form.NFC);
            if (!newSpace && !spaces.isEmpty() && !spaces.contains(wanted)) {
                err.println("add: " + to + " holds no ApplicationSpace '" + space + "' (it holds " + spaces + "):"
                        + " give --new-space to create it, or name one of those");
                return USAGE;
            }
        } catch (RemoteException e) {
            err.println("no answer from the ApplicationSpacesModule at " + to + ": " + e.getMessage());
            return RUNTIME_ERROR;
        }
        out.println("adding " + sets.size() + " TrajectorySets from " + folder + " to ApplicationSpace '" + space
                + "' of " + to);
        SetFeeder feeder = new SetFeeder(module, to.toString(), out, err, terminal);
        // SIGTERM or Ctrl-C: say what was done and how to finish (sets already there are skipped)
        Thread interrupted = new Thread(() -> {
            SetFeeder.Result so = feeder.stop(10_000); // the set being added is finished first
            err.println((terminal ? "\n" : "") + "add interrupted: " + so.added() + " added, " + so.skipped()
                    + " already there, " + so.failed() + " failed of " + sets.size() + "; run the same command again"
                    + " to add the rest (the sets already there are skipped)");
            err.flush();
        }, "add-interrupted");
        Runtime.getRuntime().addShutdownHook(interrupted);
        SetFeeder.Result r;
        try {
            r = feeder.add(space, sets);
        } catch (SetFeeder.LostConnection e) {
            removeHook(interrupted);
            err.println(e.getMessage() + "; run the same command again to add the rest");
            return RUNTIME_ERROR;
        }
        removeHook(interrupted);
        out.println(r.added() + " added, " + r.skipped() + " already there, " + r.failed() + " failed");
        return r.failed() > 0 ? SOME_FAILED : OK;
    }
}
