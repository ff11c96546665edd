package macs.ofai.robot.testing;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

/**
 * Runs a package of JUnit tests inside a qemu guest booted from Debian's own kernel with vcan0 up
 * (kurt2-jni/ci/guest-run.sh, recipes/socketcan-qemu.md), with the JUnit Platform Console
 * Standalone runner; used by the failsafe tests of kurt2-jni and kurt2-esgm. The guest shares the
 * host's {@code /} read-only and the module's build folder read-write.
 */
public final class QemuGuest {
    private QemuGuest() {
    }

    /** What the guest ran: the tests' output, and how many succeeded and failed. */
    public record Result(String log, int succeeded, int failed) {
    }

    /** Skips (or under CI=true fails) when a tool the guest needs is missing. */
    public static void requireTools() {
        RequiredTools.require("the SocketCAN guest test",
                new RequiredTools.Tool("qemu-system-x86_64", "qemu-system-x86"), new RequiredTools.Tool("busybox", "busybox-static"),
                new RequiredTools.Tool("candump", "can-utils"), new RequiredTools.Tool("cansend", "can-utils"),
                new RequiredTools.Tool("xz", "xz-utils"), new RequiredTools.Tool("cpio", "cpio"),
                new RequiredTools.Tool("apt-get", "apt"), new RequiredTools.Tool("dpkg-deb", "dpkg"),
                new RequiredTools.Tool("strings", "binutils"));
        RequiredTools.requireShim();
    }

    /**
     * Boots the guest and runs the tests of {@code testPackage} there.
     *
     * @param kurt2Dir  kurt2-jni's folder (its ci/ scripts)
     * @param build     the build folder of the module whose tests run (shared read-write; the
     *                  guest's output goes to {@code build/guest-run})
     * @param classPath the tests' class path without JUnit's own jars, then the console standalone jar last
     * @param seconds   how long the guest may run
     */
    public static Result run(Path kurt2Dir, Path build, List<String> classPath, String testPackage, int seconds)
            throws Exception {
        Path cache = prepare(kurt2Dir, build);
        Path out = build.resolve("guest-run");
        Path reports = out.resolve("reports");
        deleteTree(out);
        Files.createDirectories(reports);
        List<String> cp = new ArrayList<>();
        String standalone = null;
        for (String e : classPath) {
            if (e.contains("junit-platform-console-standalone")) {
                standalone = e;
            } else if (!e.contains("/org/junit/") && !e.contains("/org/opentest4j/") && !e.contains("/org/apiguardian/")) {
                cp.add(e);
            }
        }
        assertTrue(standalone != null, "the console standalone runner is not in the class path " + classPath);
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        String joined = String.join(File.pathSeparator, cp);
        String script = String.join("\n",
                "set -u",
                "cd " + q(kurt2Dir.toString()),
                "echo \"guest kernel $(uname -r)\"",
                q(java) + " -XX:TieredStopAtLevel=1 --enable-native-access=ALL-UNNAMED -Dkurt2.java=" + q(java)
                        + " -Dkurt2.classpath=" + q(joined) + " -Dmacs.root=" + q(kurt2Dir.getParent().toString())
                        + " -jar " + q(standalone) + " execute --disable-banner --details=tree"
                        + " --class-path " + q(joined)
                        + " --select-package " + testPackage + " --reports-dir " + q(reports.toString()),
                "");
        Path scriptFile = out.resolve("guest-tests.sh");
        Files.writeString(scriptFile, script);
        int rc = exec(List.of("bash", kurt2Dir.resolve("ci/guest-run.sh").toString(), cache.toString(), build.toString(),
                out.toString(), scriptFile.toString(), Integer.toString(seconds)), build, seconds + 30);
        String log = Files.exists(out.resolve("guest.log")) ? Files.readString(out.resolve("guest.log"), StandardCharsets.UTF_8) : "";
        System.out.println("---- guest output ----\n" + log + "---- end of guest output ----");
        if (rc == 124 || rc == 125 || rc == 2) {
            String console = Files.exists(out.resolve("console.log")) ? Files.readString(out.resolve("console.log")) : "";
            fail("the guest did not run the tests (guest-run exit " + rc + "); console:\n" + tail(console, 3000));
        }
        Matcher succeeded = Pattern.compile("\\[\\s*(\\d+) tests successful\\s*]").matcher(log);
        Matcher failed = Pattern.compile("\\[\\s*(\\d+) tests failed\\s*]").matcher(log);
        assertTrue(succeeded.find() && failed.find(), "no test summary in the guest output");
        Result r = new Result(log, Integer.parseInt(succeeded.group(1)), Integer.parseInt(failed.group(1)));
        assertEquals(0, r.failed(), r.failed() + " guest tests failed (output above; reports in " + reports + ")");
        assertEquals(0, rc, "the guest's test run exited with " + rc);
        return r;
    }

    private static Path prepare(Path kurt2Dir, Path build) throws Exception {
        Path cache = Path.of(System.getProperty("kurt2.guest.cache", "/var/cache/kurt2-jni-guest"));
        Path parent = cache.getParent();
        // prepare-guest.sh returns at once when the cache is complete; a cache we cannot write goes under target.
        if (parent == null || !Files.isWritable(Files.exists(cache) ? cache : parent)) {
            cache = build.resolve("guest-cache");
        }
        int rc = exec(List.of("bash", kurt2Dir.resolve("ci/prepare-guest.sh").toString(), cache.toString()), build, 300);
        assertEquals(0, rc, "ci/prepare-guest.sh " + cache + " failed");
        return cache;
    }

    private static int exec(List<String> cmd, Path dir, long seconds) throws Exception {
        Process p = new ProcessBuilder(cmd).directory(dir.toFile()).inheritIO().start();
        if (!p.waitFor(seconds, TimeUnit.SECONDS)) {
            p.destroyForcibly();
            fail(String.join(" ", cmd) + " did not finish in " + seconds + " s");
        }
        return p.exitValue();
    }

    private static String q(String s) {
        return "'" + s.replace("'", "'\\''") + "'";
    }

    private static String tail(String s, int n) {
        return s.length() <= n ? s : s.substring(s.length() - n);
    }

    private static void deleteTree(Path p) throws IOException {
        if (!Files.exists(p)) {
            return;
        }
        try (Stream<Path> s = Files.walk(p)) {
            for (Path x : s.sorted((a, b) -> b.getNameCount() - a.getNameCount()).toList()) {
                Files.delete(x);
            }
        }
    }
}
