package macs.ofai.learning.esgm;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.function.Predicate;

/** A JVM started by a test with the test's class path; its output is collected line by line. */
final class JavaProcess implements AutoCloseable {
    private final Process process;
    private final List<String> lines = new ArrayList<>();
    final String name;

    JavaProcess(String name, Path dir, List<String> jvmArgs, String mainClass, String... args) throws IOException {
        this(name, dir, List.of(), withLoopbackHostName(jvmArgs), mainClass, args);
    }

    private static List<String> withLoopbackHostName(List<String> jvmArgs) {
        List<String> out = new ArrayList<>(List.of("-Djava.rmi.server.hostname=127.0.0.1"));
        out.addAll(jvmArgs);
        return out;
    }

    /**
     * A JVM started through {@code prefix} (e.g. {@code ip netns exec NAME}, which runs it in a
     * network namespace), with the JVM options {@code jvmArgs}.
     */
    JavaProcess(String name, Path dir, List<String> prefix, List<String> jvmArgs, String mainClass, String... args)
            throws IOException {
        this.name = name;
        String cp = System.getProperty("surefire.test.class.path", System.getProperty("java.class.path"));
        List<String> cmd = new ArrayList<>(prefix);
        cmd.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        cmd.add("-Xmx256m");
        cmd.add("-XX:TieredStopAtLevel=1");
        cmd.addAll(jvmArgs);
        cmd.add("-cp");
        cmd.add(cp);
        cmd.add(mainClass);
        cmd.addAll(List.of(args));
        process = new ProcessBuilder(cmd).directory(dir.toFile()).redirectErrorStream(true).start();
        Thread t = new Thread(() -> {
            try (BufferedReader r = new BufferedReader(new InputStreamReader(process.getInputStream(), StandardCharsets.UTF_8))) {
                String line;
                while ((line = r.readLine()) != null) {
                    synchronized (lines) {
                        lines.add(line);
                        lines.notifyAll();
                    }
                }
            } catch (IOException ignored) {
                // gone
            }
        }, name + " output");
        t.setDaemon(true);
        t.start();
    }

    /** The first output line matching, waiting at most {@code millis}. @throws IllegalStateException if none came */
    String awaitLine(Predicate<String> p, long millis) throws InterruptedException {
        long deadline = System.currentTimeMillis() + millis;
        synchronized (lines) {
            while (true) {
                for (String l : lines) {
                    if (p.test(l)) {
                        return l;
                    }
                }
                long left = deadline - System.currentTimeMillis();
                if (left <= 0 || !process.isAlive() && lines.stream().noneMatch(p)) {
                    if (left <= 0 || !process.isAlive()) {
                        throw new IllegalStateException(name + ": expected output did not come; output:\n" + output());
                    }
                }
                lines.wait(Math.min(left, 100));
            }
        }
    }

    String output() {
        synchronized (lines) {
            return String.join("\n", lines);
        }
    }

    /** Sends ENTER (ModuleManager's stop). */
    void pressEnter() throws IOException {
        OutputStream in = process.getOutputStream();
        in.write('\n');
        in.flush();
    }

    /** Waits for the exit; @return the status, or -1 if it had to be killed */
    int awaitExit(long millis) throws InterruptedException {
        if (process.waitFor(millis, TimeUnit.MILLISECONDS)) {
            return process.exitValue();
        }
        process.destroyForcibly().waitFor(5, TimeUnit.SECONDS);
        return -1;
    }

    /** Kills the process at once (SIGKILL): no shutdown hook runs, sockets are dropped. */
    void kill() throws InterruptedException {
        process.destroyForcibly().waitFor(10, TimeUnit.SECONDS);
    }

    boolean isAlive() {
        return process.isAlive();
    }

    @Override
    public void close() {
        if (process.isAlive()) {
            process.destroy();
            try {
                if (!process.waitFor(5, TimeUnit.SECONDS)) {
                    process.destroyForcibly().waitFor(5, TimeUnit.SECONDS);
                }
            } catch (InterruptedException e) {
                process.destroyForcibly();
                Thread.currentThread().interrupt();
            }
        }
    }
}
