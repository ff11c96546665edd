package macs.ofai.robot.kurt2;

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

import macs.ofai.robot.testing.RequiredTools;
import org.junit.jupiter.api.Test;

/**
 * Real SocketCAN: boots Debian's own kernel under qemu (ci/guest-run.sh, recipes/socketcan-qemu.md)
 * with vcan0 up and runs the guest-side tests of package {@code macs.ofai.robot.kurt2.guest} there
 * with the JUnit Platform Console Standalone runner; fails when any of them fails or none ran.
 * Needs qemu-system-x86 and busybox-static (and can-utils in the host root the guest shares), and the
 * shim (gcc): skipped with the reason and the packages when they are missing, a failure when CI=true.
 */
class GuestSocketCanIT {

    private static void requireTools() {
        RequiredTools.require("the SocketCAN guest test",
                new RequiredTools.Tool("qemu-system-x86_64", "qemu-system-x86"), new RequiredTools.Tool("busybox", "busybox-static"),
                new RequiredTools.Tool("candump", "can-utils"), new RequiredTools.Tool("cansend", "can-utils"),
                new RequiredTools.Tool("xz", "xz-utils"), new RequiredTools.Tool("cpio", "cpio"),
                new RequiredTools.Tool("apt-get", "apt"), new RequiredTools.Tool("dpkg-deb", "dpkg"),
                new RequiredTools.Tool("strings", "binutils"));
        RequiredTools.requireShim();
    }

    private static Path prepareGuest(Path basedir, Path build) throws Exception {
        Path cache = Path.of(System.getProperty("kurt2.guest.cache", "/var/cache/kurt2-jni-guest"));
        Path parent = cache.getParent();
        // prepare-guest.sh returns at once when the cache is complete; a cache we cannot write goes under target.
        if (parent == null || !Files.isWritable(Files.exists(cache) ? cache : parent)) {
            cache = build.resolve("guest-cache");
        }
        int rc = run(List.of("bash", basedir.resolve("ci/prepare-guest.sh").toString(), cache.toString()), build, 300);
        assertEquals(0, rc, "ci/prepare-guest.sh " + cache + " failed");
        return cache;
    }

    private static int run(List<String> cmd, Path dir, long seconds) throws Exception {
        Process p = new ProcessBuilder(cmd).directory(dir.toFile()).inheritIO().start();
        if (!p.waitFor(seconds, TimeUnit.SECONDS)) {
            p.destroyForcibly();
            fail(String.join(" ", cmd) + " did not finish in " + seconds + " s");
        }
        return p.exitValue();
    }

    @Test
    void socketCanTestsPassInTheQemuGuest() throws Exception {
        requireTools();
        Path basedir = Path.of(System.getProperty("kurt2.basedir", ".")).toAbsolutePath();
        Path build = Path.of(System.getProperty("kurt2.build", "target")).toAbsolutePath();
        Path cache = prepareGuest(basedir, build);
        Path out = build.resolve("guest-run");
        Path reports = out.resolve("reports");
        deleteTree(out);
        Files.createDirectories(reports);

        // Class path for the guest: everything but JUnit's own jars, which the console standalone jar brings.
        List<String> cp = new ArrayList<>();
        cp.add(build.resolve("classes").toString());
        cp.add(build.resolve("test-classes").toString());
        String standalone = null;
        for (String e : Files.readString(build.resolve("test-classpath.txt")).trim().split(File.pathSeparator)) {
            if (e.contains("junit-platform-console-standalone")) {
                standalone = e;
            } else if (!e.contains("/org/junit/") && !e.contains("/org/opentest4j/") && !e.contains("/org/apiguardian/")) {
                cp.add(e);
            }
        }
        assertTrue(standalone != null, "the console standalone runner is not in " + build.resolve("test-classpath.txt"));
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        String classPath = String.join(File.pathSeparator, cp);
        String script = String.join("\n",
                "set -u",
                "cd " + q(basedir.toString()),
                "echo \"guest kernel $(uname -r)\"",
                q(java) + " -XX:TieredStopAtLevel=1 --enable-native-access=ALL-UNNAMED -Dkurt2.java=" + q(java) + " -Dkurt2.classpath=" + q(classPath)
                        + " -jar " + q(standalone) + " execute --disable-banner --details=tree"
                        + " --class-path " + q(classPath)
                        + " --select-package macs.ofai.robot.kurt2.guest --reports-dir " + q(reports.toString()),
                "");
        Path scriptFile = out.resolve("guest-tests.sh");
        Files.writeString(scriptFile, script);
        int rc = run(List.of("bash", basedir.resolve("ci/guest-run.sh").toString(), cache.toString(), build.toString(),
                out.toString(), scriptFile.toString(), "300"), build, 330);
        String log = Files.exists(out.resolve("guest.log")) ? Files.readString(out.resolve("guest.log"), StandardCharsets.UTF_8) : "";
        System.out.println("---- guest output ----\n" + log + "---- end of guest output ----");
        if (rc == 124 || rc == 125 || rc == 2) {
            String console = Files.exists(out.resolve("console.log")) ? Files.readString(out.resolve("console.log")) : "";
            fail("the guest did not run the tests (guest-run exit " + rc + "); console:\n" + tail(console, 3000));
        }
        Matcher succeeded = Pattern.compile("\\[\\s*(\\d+) tests successful\\s*]").matcher(log);
        Matcher failed = Pattern.compile("\\[\\s*(\\d+) tests failed\\s*]").matcher(log);
        assertTrue(succeeded.find() && failed.find(), "no test summary in the guest output");
        int ok = Integer.parseInt(succeeded.group(1));
        int bad = Integer.parseInt(failed.group(1));
        assertEquals(0, bad, bad + " guest tests failed (output above; reports in " + reports + ")");
        assertTrue(ok >= 13, "only " + ok + " guest tests ran");
        assertEquals(0, rc, "the guest's test run exited with " + rc);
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
