package macs.ofai.learning.modules.management;

import java.io.IOException;
import java.io.PrintStream;
import java.io.RandomAccessFile;
import java.lang.management.ManagementFactory;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.rmi.RemoteException;
import java.time.Instant;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import java.util.concurrent.TimeUnit;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;


/**
 * Starts, watches and stops the processes of a {@link Deployment} (DESIGN 9, {@code bin/architecture
 * up}): the registry, then every module and program as a JVM of its own, in dependency order,
 * each after the one before has come up (a module once it is bound in the registry); each writes to
 * {@code <logs>/<ID>.log}. A process that does not come up within its bound fails the start: it is
 * named with the tail of its log and everything started is stopped again. A process that dies
 * later is reported with its exit status and log tail and restarted with back-off (1, 2, 4 … 30 s)
 * at most {@code restarts} times; the ApplicationSpacesModule restarts from its durable store.
 * {@link #stop} stops them in reverse order, each by SIGTERM (a module unbinds and saves as under
 * ModuleManager), forcibly only after its bound.
 *
 * <p>The state (process IDs, states, restarts) is kept in {@code <logs>/../run/<name>.json}, read by
 * {@code status} and {@code down}. Every process runs under {@link Supervised}, so none outlives
 * the supervisor.
 */
final class Supervisor implements AutoCloseable {

    private static final Logger LOG = LoggerFactory.getLogger(Supervisor.class);
    private static final int TAIL_LINES = 15;
    static final String REGISTRY_ID = "registry";
    /** System property: JVM options (comma-separated) for every process started, e.g. -Xmx512m. */
    static final String CHILD_OPTIONS = "macs.child.jvmOptions";

    /** How a JVM of the deployment is started: the java command, class path and options. */
    record Launch(Path java, String classPath, List<String> jvmOptions) {
        Launch {
            jvmOptions = List.copyOf(jvmOptions);
        }

        /** The launch of this JVM's own java, class path and the options that must carry over. */
        static Launch ofThisJvm() {
            Path javaExe = Path.of(System.getProperty("java.home"), "bin", "java");
            List<String> opts = new ArrayList<>();
            for (String a : ManagementFactory.getRuntimeMXBean().getInputArguments()) {
                if (a.startsWith("--add-modules") || a.startsWith("--enable-native-access")
                        || a.startsWith("--sun-misc-unsafe") || a.startsWith("-Djava.library.path")) {
                    opts.add(a);
                }
            }
            // the modules' kernels use the Vector API where the supervisor was told the JDK has it (bin/architecture
            // checks): the incubator warning then goes to their logs, not to the terminal of up
            if (Boolean.getBoolean("macs.child.vector") && opts.stream().noneMatch(a -> a.startsWith("--add-modules"))) {
                opts.add("--add-modules=jdk.incubator.vector");
            }
            String more = System.getProperty(CHILD_OPTIONS);
            if (more != null && !more.isBlank()) {
                opts.addAll(List.of(more.strip().split("\\s*,\\s*")));
            }
            return new Launch(javaExe, System.getProperty("java.class.path"), opts);
        }
    }

    /** What a process is doing. */
    enum State { STARTING, UP, RESTARTING, FINISHED, FAILED, STOPPING, STOPPED }

    /** One process of the deployment under supervision. */
    private final class Child {
        final String id;
        final Deployment.Process spec; // null for a registry
        final RmiEndpoints.RegistryAddress registry; // for a registry
        final Path log;
        volatile java.lang.Process process;
        volatile State state = State.STARTING;
        volatile int restarts;
        volatile Integer lastExit;

        Child(String id, Deployment.Process spec, RmiEndpoints.RegistryAddress registry) {
            this.id = id;
            this.spec = spec;
            this.registry = registry;
            this.log = runLogs.resolve(id + ".log");
        }

        String kind() {
            return spec == null ? "registry at " + registry : spec instanceof Deployment.Module m ? m.config().type() : "program "
                    + ((Deployment.Program) spec).main();
        }

        int waitSeconds() {
            return spec == null ? Deployment.DEFAULT_WAIT_SECONDS : spec.waitSeconds();
        }

        int maxRestarts() {
            return spec == null ? Deployment.DEFAULT_RESTARTS : spec.restarts();
        }
    }

    /** A process did not come up. */
    static final class StartException extends Exception {
        private static final long serialVersionUID = 1L;

        StartException(String message) {
            super(message);
        }
    }

    private final Deployment deployment;
    private final String host;
    private final Path tls;
    private final Launch launch;
    private final PrintStream out;
    private final List<Child> children = new ArrayList<>();
    private final Path stateFile;
    private volatile boolean stopping;
    private final Instant started = Instant.now();
    /** This run's log folder: {@code <logs>/<deployment>[-<host>]/<UTC start time>}. */
    private final Path runLogs;
    /** The lock on {@code <state file>.lock}, held from the start to the end of this supervisor (the kernel releases it on death). */
    private macs.ofai.tools.ProcessLock lock;

    /**
     * A supervisor of the processes of {@code deployment} that run on {@code host} (null: those
     * without a host, i.e. this machine), writing its messages to {@code out}; {@code tls} is the
     * host's certificate folder (the registries it starts speak TLS with it), or null for plain
     * RMI on loopback.
     */
    Supervisor(Deployment deployment, String host, Path tls, Launch launch, PrintStream out) {
        this.deployment = Objects.requireNonNull(deployment, "deployment");
        this.host = host;
        this.tls = tls;
        this.launch = Objects.requireNonNull(launch, "launch");
        this.out = Objects.requireNonNull(out, "out");
        this.stateFile = stateFile(deployment, host);
        this.runLogs = logsOf(deployment, host).resolve(java.time.format.DateTimeFormatter.ofPattern("yyyyMMdd-HHmmss")
                .withZone(java.time.ZoneOffset.UTC).format(started));
    }

    /**
     * The folder of the runs' logs of {@code d}'s part on {@code host} (null: this machine):
     * {@code <logs>/<deployment>[-<host>]}, holding one folder per run (its UTC start time) and
     * {@code latest}, a link to the newest.
     */
    static Path logsOf(Deployment d, String host) {
        return d.logs().resolve(d.name() + (host == null ? "" : "-" + host));
    }

    /** This run's log folder. */
    Path runLogs() {
        return runLogs;
    }

    /** Makes {@code <logs of the deployment>/latest} link to this run's folder (replacing the link only). */
    private void linkLatest() {
        Path latest = runLogs.resolveSibling("latest");
        Path tmp = runLogs.resolveSibling(".latest-" + ProcessHandle.current().pid());
        try {
            Files.deleteIfExists(tmp);
            Files.createSymbolicLink(tmp, runLogs.getFileName());
            if (Files.exists(latest, java.nio.file.LinkOption.NOFOLLOW_LINKS)
                    && !Files.isSymbolicLink(latest)) {
                Files.delete(tmp); // something the user made: left alone
                return;
            }
            macs.ofai.learning.io.AtomicFile.replace(tmp, latest);
        } catch (IOException | UnsupportedOperationException e) {
            out.println("note: cannot link " + latest + " to this run's logs (" + e.getMessage() + "); they are in "
                    + runLogs);
        }
    }

    /** The state file of the supervisor of {@code d}'s part on {@code host} (null: this machine). */
    static Path stateFile(Deployment d, String host) {
        return d.logs().resolveSibling("run").resolve(d.name() + (host == null ? "" : "-" + host) + ".json");
    }

    /**
     * Starts the registry (where it runs on this host) and every process of this host, each after
     * the one before it came up.
     *
     * @throws StartException naming the process that did not come up, with its log tail; what was
     *                        started is stopped again
     */
    void start() throws StartException, IOException {
        Files.createDirectories(stateFile.getParent());
        lockDeployment();
        refuseSecondSupervisor();
        Files.createDirectories(runLogs);
        linkLatest();
        writeState(); // found by status and down from the first instant, while the processes start
        try {
            List<RmiEndpoints.RegistryAddress> registries = deployment.registriesOn(host);
            if (registries.isEmpty() && host == null) {
                registries = List.of(deployment.registry());
            }
            for (RmiEndpoints.RegistryAddress a : registries) {
                if (startsRegistry(a)) {
                    Child r = new Child(registries.size() == 1 ? REGISTRY_ID : REGISTRY_ID + "-" + a.host() + "-"
                            + a.port(), null, a);
                    children.add(r);
                    launch(r);
                }
            }
            for (Deployment.Process p : deployment.processes()) {
                if (Objects.equals(p.host(), host)) {
                    Child c = new Child(p.id(), p, null);
                    children.add(c);
                    launch(c);
                }
            }
        } catch (StartException | IOException | RuntimeException e) {
            stop();
            throw e;
        }
        writeState();
    }

    /** Whether a registry at {@code a} is this one's to start: on this machine, and none answers there. */
    private static boolean startsRegistry(RmiEndpoints.RegistryAddress a) {
        try {
            return RmiEndpoints.isLocal(a.host()) && !RmiEndpoints.registryAnswers(a, 500);
        } catch (java.net.UnknownHostException e) {
            return false;
        }
    }

    /** The lock file of this supervisor's state file. */
    static Path lockFile(Deployment d, String host) {
        Path state = stateFile(d, host);
        return state.resolveSibling(state.getFileName() + ".lock");
    }

    /**
     * Takes the deployment's lock (an OS lock on {@link #lockFile}, held for this process's life) and
     * writes this process's ID into it; refuses where another supervisor holds it, naming its process.
     */
    private void lockDeployment() throws StartException, IOException {
        Path file = lockFile(deployment, host);
        java.util.Optional<macs.ofai.tools.ProcessLock> l = macs.ofai.tools.ProcessLock.tryTake(file);
        if (l.isEmpty()) {
            throw new StartException("deployment '" + deployment.name() + "' is already up or starting (process "
                    + macs.ofai.tools.ProcessLock.holder(file) + " holds " + file + "); stop it with bin/architecture down "
                    + deployment.file() + (host == null ? "" : " --host " + host));
        }
        lock = l.get();
    }

    private void refuseSecondSupervisor() throws StartException {
        SupervisorState state = readState(deployment, host);
        if (state != null && state.pid() != ProcessHandle.current().pid() && state.alive()) {
            long pid = state.pid();
            throw new StartException("deployment '" + deployment.name() + "' is already up (process " + pid
                    + ", state " + stateFile + "); stop it with bin/architecture down " + deployment.file());
        }
    }

    /** Starts {@code c} and waits until it is up. */
    private void launch(Child c) throws StartException, IOException {
        c.state = State.STARTING;
        long offset = Files.exists(c.log) ? Files.size(c.log) : 0;
        Files.writeString(c.log, "---- " + Instant.now() + " starting " + c.id + " (" + c.kind() + ")\n",
                StandardCharsets.UTF_8, java.nio.file.StandardOpenOption.CREATE, java.nio.file.StandardOpenOption.APPEND);
        ProcessBuilder b = new ProcessBuilder(command(c));
        b.directory(deployment.file().toAbsolutePath().getParent().toFile());
        b.redirectErrorStream(true);
        b.redirectOutput(ProcessBuilder.Redirect.appendTo(c.log.toFile()));
        java.lang.Process p = b.start();
        p.getOutputStream().close(); // no console: ENTER never comes; the process stops on SIGTERM
        c.process = p;
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(c.waitSeconds());
        while (!isUp(c, offset)) {
            if (!p.isAlive()) {
                c.lastExit = p.exitValue();
                c.state = State.FAILED;
                throw new StartException(c.id + " (" + c.kind() + ") exited with status " + p.exitValue()
                        + " before it came up; the end of " + c.log + ":\n" + tail(c.log));
            }
            if (System.nanoTime() > deadline) {
                c.state = State.FAILED;
                throw new StartException(c.id + " (" + c.kind() + ") did not come up within " + c.waitSeconds()
                        + " s; the end of " + c.log + ":\n" + tail(c.log));
            }
            sleep(100);
        }
        c.state = State.UP;
        out.println("  up  " + c.id + " (" + c.kind() + ", process " + p.pid() + ")");
        out.flush();
        p.onExit().thenRun(() -> exited(c, p));
    }

    /** util-linux's setsid, where this machine has it (else null). */
    private static final Path SETSID = java.util.stream.Stream.of("/usr/bin/setsid", "/bin/setsid").map(Path::of)
            .filter(Files::isExecutable).findFirst().orElse(null);

    private List<String> command(Child c) {
        List<String> cmd = new ArrayList<>();
        // each child in a session and process group of its own: Ctrl-C in the terminal of up reaches up
        // alone, which stops the children in reverse order (without, the terminal's SIGINT reached them all
        // at once); setsid execs the JVM in place, so the process started is the JVM
        if (SETSID != null) {
            cmd.add(SETSID.toString());
        }
        cmd.add(launch.java().toString());
        cmd.addAll(launch.jvmOptions());
        cmd.add("-Djdk.serialFilterFactory=macs.ofai.tools.SerialFilter$Factory");
        cmd.add("-D" + RmiEndpoints.PORT_PROPERTY + "=" + deployment.registry().port());
        cmd.add("-D" + Supervised.SUPERVISOR + "=" + ProcessHandle.current().pid());
        String address = host == null ? null : deployment.hosts().get(host);
        if (address != null) {
            cmd.add("-Djava.rmi.server.hostname=" + address);
        }
        cmd.add("-cp");
        cmd.add(launch.classPath());
        cmd.add(Supervised.class.getName());
        if (c.spec == null) {
            cmd.addAll(List.of(ModuleManager.class.getName(), "--registry", c.registry.toString()));
            if (tls != null) {
                cmd.addAll(List.of("--tls", tls.toString()));
            }
        } else if (c.spec instanceof Deployment.Module m) {
            if (address != null) {
                // across hosts: RegistryHost, TLS parameters and the URLs of the other hosts' modules are
                // derived from the deployment (Placement), the LAModule file stays as it is
                cmd.addAll(cmd.indexOf("-cp"), Placement.of(deployment, host, tls).jvmOptions());
            }
            cmd.add(ModuleManager.class.getName());
            cmd.add(m.config().file().toAbsolutePath().toString());
        } else if (c.spec instanceof Deployment.Program pr) {
            cmd.add(pr.main());
            cmd.addAll(programArgs(pr, address));
        }
        return cmd;
    }

    /**
     * A program's arguments with {@code ${host}} replaced by its host's address (127.0.0.1 on
     * this machine) and {@code ${tls}} by its host's certificate folder; without one, a
     * {@code ${tls}} argument is left out together with the option before it ({@code --tls}).
     */
    private List<String> programArgs(Deployment.Program pr, String address) {
        List<String> out = new ArrayList<>();
        for (String a : pr.args()) {
            if (a.equals("${tls}") && tls == null) {
                if (!out.isEmpty() && out.get(out.size() - 1).startsWith("--")) {
                    out.remove(out.size() - 1);
                }
                continue;
            }
            out.add(a.replace("${host}", address == null ? "127.0.0.1" : address)
                    .replace("${tls}", tls == null ? "" : tls.toAbsolutePath().toString()));
        }
        return out;
    }

    private boolean isUp(Child c, long logOffset) throws IOException {
        if (c.spec == null) {
            return RmiEndpoints.registryAnswers(c.registry, 200);
        }
        if (c.spec instanceof Deployment.Module m) {
            try {
                return Arrays.asList(RmiEndpoints.registryAt(deployment.registryOf(m)).list()).contains(m.id());
            } catch (RemoteException e) {
                return false;
            }
        }
        Deployment.Program pr = (Deployment.Program) c.spec;
        if (pr.ready() == null) {
            return c.process.isAlive() && c.process.info().startInstant()
                    .map(t -> t.plusSeconds(1).isBefore(Instant.now())).orElse(true);
        }
        if (pr.ready().startsWith("port:")) {
            int port = Integer.parseInt(pr.ready().substring(5));
            String h = host == null ? "127.0.0.1" : deployment.hosts().getOrDefault(host, "127.0.0.1");
            try (Socket s = new Socket()) {
                s.connect(new InetSocketAddress(h, port), 200);
                return true;
            } catch (IOException e) {
                return false;
            }
        }
        String text = pr.ready().substring(4);
        try (RandomAccessFile f = new RandomAccessFile(c.log.toFile(), "r")) {
            if (f.length() <= logOffset) {
                return false;
            }
            f.seek(logOffset);
            byte[] b = new byte[(int) Math.min(f.length() - logOffset, 1 << 20)];
            f.readFully(b);
            return new String(b, StandardCharsets.UTF_8).contains(text);
        }
    }

    /** A process ended: reported, and restarted with back-off unless the deployment is stopping. */
    private void exited(Child c, java.lang.Process p) {
        if (c.process != p) {
            return;
        }
        c.lastExit = p.exitValue();
        if (stopping || c.state == State.STOPPING || c.state == State.STOPPED) {
            return;
        }
        boolean program = c.spec instanceof Deployment.Program;
        if (program && p.exitValue() == 0) {
            c.state = State.FINISHED;
            LOG.info("{} finished (status 0)", c.id);
            out.println("  " + c.id + " finished (status 0)");
            writeStateQuietly();
            return;
        }
        String tail = tail(c.log);
        LOG.warn("{} died with status {}; the end of {}:\n{}", c.id, p.exitValue(), c.log, tail);
        out.println("  " + c.id + " died with status " + p.exitValue() + "; the end of " + c.log + ":\n" + tail);
        if (c.restarts >= c.maxRestarts()) {
            c.state = State.FAILED;
            out.println("  " + c.id + " is not restarted again (restarted " + c.restarts + " times)");
            writeStateQuietly();
            return;
        }
        c.state = State.RESTARTING;
        writeStateQuietly();
        long backoff = Math.min(30_000L, 1000L << Math.min(c.restarts, 5));
        c.restarts++;
        Thread t = new Thread(() -> {
            sleep(backoff);
            if (stopping) {
                return;
            }
            try {
                out.println("  restarting " + c.id + " (restart " + c.restarts + " of at most " + c.maxRestarts()
                        + ", after " + backoff / 1000 + " s)");
                launch(c);
                writeState();
            } catch (StartException | IOException e) {
                c.state = State.FAILED;
                out.println("  restarting " + c.id + " failed: " + e.getMessage());
                writeStateQuietly();
            }
        }, "restart " + c.id);
        t.setDaemon(true);
        t.start();
    }

    /** Stops every process, in reverse start order; returns once all have ended. */
    synchronized void stop() {
        stopping = true;
        List<Child> reverse = new ArrayList<>(children);
        java.util.Collections.reverse(reverse);
        for (Child c : reverse) {
            java.lang.Process p = c.process;
            if (p == null || !p.isAlive()) {
                if (c.state != State.FAILED && c.state != State.FINISHED) {
                    c.state = State.STOPPED;
                }
                continue;
            }
            c.state = State.STOPPING;
            p.destroy(); // SIGTERM: ModuleManager unbinds and saves
            try {
                if (!p.waitFor(Math.max(30, c.waitSeconds()), TimeUnit.SECONDS)) {
                    out.println("  " + c.id + " did not stop within " + Math.max(30, c.waitSeconds())
                            + " s; killing it");
                    p.destroyForcibly().waitFor(10, TimeUnit.SECONDS);
                }
            } catch (InterruptedException e) {
                p.destroyForcibly();
                Thread.currentThread().interrupt();
            }
            c.state = State.STOPPED;
            c.lastExit = p.isAlive() ? null : p.exitValue();
            out.println("  stopped " + c.id + (c.lastExit == null ? "" : " (status " + c.lastExit + ")"));
            out.flush();
        }
        if (lock == null) {
            return; // another supervisor's state: not ours to remove
        }
        try {
            Files.deleteIfExists(stateFile);
        } catch (IOException e) {
            LOG.warn("cannot remove the state file {}: {}", stateFile, e.toString());
        }
        lock.close();
        lock = null;
    }

    @Override
    public void close() {
        stop();
    }

    /** The processes: ID, kind, process ID, state, restarts, last exit status, log. */
    List<SupervisorState.Child> processes() {
        List<SupervisorState.Child> out = new ArrayList<>();
        for (Child c : children) {
            java.lang.Process p = c.process;
            out.add(new SupervisorState.Child(c.id, c.kind(), p == null ? null : p.pid(),
                    c.state.name().toLowerCase(java.util.Locale.ROOT), c.restarts, c.lastExit, c.log.toString()));
        }
        return out;
    }

    private void writeStateQuietly() {
        try {
            writeState();
        } catch (IOException e) {
            LOG.warn("cannot write the state file {}: {}", stateFile, e.toString());
        }
    }

    /** Writes the state file whole (a temporary file renamed over it). */
    private synchronized void writeState() throws IOException {
        if (stopping) {
            return;
        }
        SupervisorState s = new SupervisorState(deployment.file().toAbsolutePath().toString(), deployment.name(),
                ProcessHandle.current().pid(), host, deployment.registry().toString(), started.toString(), processes());
        macs.ofai.learning.io.AtomicFile.writeString(stateFile, s.json());
    }

    /**
     * The state of the supervisor of {@code d}'s part on {@code host} (null: this machine), or null
     * where there is none (or it does not read).
     */
    static SupervisorState readState(Deployment d, String host) {
        return SupervisorState.read(stateFile(d, host)).orElse(null);
    }

    /** The last lines of {@code log}. */
    static String tail(Path log) {
        try (RandomAccessFile f = new RandomAccessFile(log.toFile(), "r")) {
            long from = Math.max(0, f.length() - 8192);
            f.seek(from);
            byte[] b = new byte[(int) (f.length() - from)];
            f.readFully(b);
            String[] lines = new String(b, StandardCharsets.UTF_8).split("\n");
            int first = Math.max(0, lines.length - TAIL_LINES);
            StringBuilder s = new StringBuilder();
            for (int i = first; i < lines.length; i++) {
                s.append("    | ").append(lines[i]).append('\n');
            }
            return s.toString();
        } catch (IOException e) {
            return "    (no log: " + e.getMessage() + ")\n";
        }
    }

    private static void sleep(long millis) {
        try {
            Thread.sleep(millis);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
