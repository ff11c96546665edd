package macs.ofai.learning.modules.it;

import java.io.IOException;
import java.io.OutputStream;
import java.net.ServerSocket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;

import macs.ofai.learning.modules.management.ModuleManager;

/**
 * Starts modules as separate JVMs through ModuleManager, with the JDK and class path of the tests,
 * on a free registry port; remembers them so that {@link #close()} kills what is left.
 */
public final class ModuleProcesses implements AutoCloseable {

    /** One started JVM and the files its output goes to. */
    public record Launched(String name, Process process, Path out, Path err) {
        public String output() {
            return read(out) + read(err);
        }

        private static String read(Path p) {
            try {
                return Files.exists(p) ? Files.readString(p) : "";
            } catch (IOException e) {
                return "(unreadable: " + e + ")";
            }
        }

        /** Presses ENTER in the module's console. */
        public void enter() throws IOException {
            OutputStream in = process.getOutputStream();
            in.write('\n');
            in.flush();
        }

        /** SIGTERM. */
        public void terminate() {
            process.destroy();
        }

        /** SIGKILL. */
        public void kill() throws InterruptedException {
            process.destroyForcibly();
            process.waitFor(20, TimeUnit.SECONDS);
        }

        /** Waits for the process to end; @return its exit status */
        public int waitFor(Duration d) throws InterruptedException {
            if (!process.waitFor(d.toMillis(), TimeUnit.MILLISECONDS)) {
                throw new AssertionError(name + " did not end within " + d + ":\n" + output());
            }
            return process.exitValue();
        }
    }

    private final Path logs;
    private final int port;
    private final List<Launched> started = new ArrayList<>();
    private final List<String> jvmOptions = new ArrayList<>();
    private int count;

    public ModuleProcesses(Path logs) throws IOException {
        this.logs = logs;
        Files.createDirectories(logs);
        this.port = freePort();
    }

    public int port() {
        return port;
    }

    /** Extra options of the JVMs started from now on (e.g. a system property); may be changed. */
    public List<String> jvmOptions() {
        return jvmOptions;
    }

    public static int freePort() throws IOException {
        try (ServerSocket s = new ServerSocket(0, 1, java.net.InetAddress.getLoopbackAddress())) {
            return s.getLocalPort();
        }
    }

    /** The command line of a JVM running {@code mainClass} like the tests run. */
    public List<String> command(String mainClass, String... args) {
        List<String> cmd = new ArrayList<>();
        cmd.add(ProcessHandle.current().info().command().orElseThrow());
        cmd.add("-cp");
        cmd.add(System.getProperty("java.class.path"));
        cmd.add("-Djava.rmi.server.hostname=127.0.0.1");
        cmd.add("-Dmacs.rmi.registryPort=" + port);
        cmd.add("-Xmx256m");
        cmd.add("-XX:TieredStopAtLevel=1");
        cmd.add("-XX:+UseSerialGC");
        cmd.add("--enable-native-access=ALL-UNNAMED"); // sqlite-jdbc loads its native library
        cmd.addAll(jvmOptions);
        cmd.add(mainClass);
        cmd.addAll(List.of(args));
        return cmd;
    }

    /** Starts {@code mainClass args} and returns at once. */
    public Launched launch(String name, String mainClass, String... args) throws IOException {
        int n = ++count;
        Path out = logs.resolve(n + "-" + name + ".out");
        Path err = logs.resolve(n + "-" + name + ".err");
        ProcessBuilder pb = new ProcessBuilder(command(mainClass, args));
        pb.redirectOutput(out.toFile());
        pb.redirectError(err.toFile());
        Launched l = new Launched(name, pb.start(), out, err);
        started.add(l);
        return l;
    }

    /** Runs ModuleManager with {@code args} to its end; @return the launched process (ended) */
    public Launched runModuleManager(String name, Duration limit, String... args) throws IOException, InterruptedException {
        Launched l = launch(name, ModuleManager.class.getName(), args);
        l.waitFor(limit);
        return l;
    }

    /** Starts a registry process and waits until it runs. */
    public Launched startRegistry() throws IOException, InterruptedException {
        Launched l = launch("registry", ModuleManager.class.getName(), "--registry", "127.0.0.1:" + port);
        awaitOutput(l, "registry running at", Duration.ofSeconds(30));
        return l;
    }

    /** Starts ModuleManager on {@code config} and waits until the module is bound. */
    public Launched startModule(Path config) throws IOException, InterruptedException {
        String name = config.getFileName().toString().replace(".xml", "");
        Launched l = launch(name, ModuleManager.class.getName(), config.toString());
        awaitOutput(l, "bound //", Duration.ofSeconds(60));
        return l;
    }

    /** Waits until the process printed {@code text}; fails if it ended first or time ran out. */
    public static void awaitOutput(Launched l, String text, Duration limit) throws InterruptedException {
        long end = System.nanoTime() + limit.toNanos();
        while (System.nanoTime() < end) {
            if (l.output().contains(text)) {
                return;
            }
            if (!l.process().isAlive()) {
                throw new AssertionError(l.name() + " ended (status " + l.process().exitValue() + ") before printing '"
                        + text + "':\n" + l.output());
            }
            Thread.sleep(50);
        }
        throw new AssertionError(l.name() + " did not print '" + text + "' within " + limit + ":\n" + l.output());
    }

    /** Polls {@code condition} until true; fails with {@code what} after {@code limit}. */
    public static void await(String what, Duration limit, BooleanSupplier condition) throws InterruptedException {
        long end = System.nanoTime() + limit.toNanos();
        while (System.nanoTime() < end) {
            if (condition.getAsBoolean()) {
                return;
            }
            Thread.sleep(100);
        }
        throw new AssertionError("timed out after " + limit + " waiting for " + what);
    }

    public List<Launched> started() {
        return List.copyOf(started);
    }

    /** Everything the processes printed, for failure messages. */
    public String allOutput() {
        StringBuilder b = new StringBuilder();
        for (Launched l : started) {
            b.append("----- ").append(l.name()).append('\n').append(l.output()).append('\n');
        }
        return b.toString();
    }

    @Override
    public void close() {
        for (Launched l : started) {
            if (l.process().isAlive()) {
                l.process().destroyForcibly();
            }
        }
        for (Launched l : started) {
            try {
                l.process().waitFor(20, TimeUnit.SECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
    }

    /** Writes {@code text} to {@code file} (UTF-8). */
    public static Path write(Path file, String text) throws IOException {
        Files.createDirectories(file.getParent());
        return Files.writeString(file, text, StandardCharsets.UTF_8);
    }
}
