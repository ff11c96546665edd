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
import java.util.stream.Stream;

import javax.xml.parsers.DocumentBuilder;
import javax.xml.parsers.DocumentBuilderFactory;

import org.w3c.dom.Document;
import org.w3c.dom.Element;
import org.w3c.dom.Node;
import org.w3c.dom.NodeList;
import org.xml.sax.SAXException;
import org.xml.sax.helpers.DefaultHandler;

/**
 * Runs a package of JUnit tests inside a qemu guest booted from Debian's own kernel with vcan0 up
 * (kurt2-jni/ci/guest-run.sh, recipes/socketcan-qemu.md), with the JUnit Platform Console
 * Standalone runner; used by the failsafe tests of kurt2-jni and kurt2-esgm. The guest shares the
 * host's {@code /} read-only and the module's build folder read-write.
 */
public final class QemuGuest {
    private QemuGuest() {
    }

    /**
     * What the guest ran: the tests' output, how many succeeded and failed (from the runner's XML
     * reports), and a line for each failure: the test, and the first line of its message.
     */
    public record Result(String log, int succeeded, int failed, List<String> failures) {
        public Result {
            failures = List.copyOf(failures);
        }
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
        // The runner's XML reports decide, not its console summary: they name each failed test.
        Result r = fromReports(reports, log);
        assertTrue(r.succeeded() + r.failed() > 0, "the guest ran no test: no test case in the reports in " + reports
                + " (guest-run exit " + rc + ")");
        // on one line, which bin/test's list of failures shows
        assertEquals(0, r.failed(), r.failed() + " guest test(s) failed: "
                + String.join("; ", r.failures().stream().map(String::strip).toList()) + " (reports in " + reports + ")");
        assertEquals(0, rc, "the guest's test run exited with " + rc);
        return r;
    }

    /**
     * Counts the test cases of the legacy XML reports the console runner wrote into {@code reports}:
     * a case with a {@code failure} or {@code error} child failed, one with {@code skipped} is not
     * counted, every other one succeeded.
     */
    static Result fromReports(Path reports, String log) throws Exception {
        int succeeded = 0;
        List<String> failures = new ArrayList<>();
        List<Path> files;
        try (Stream<Path> s = Files.list(reports)) {
            files = s.filter(f -> f.getFileName().toString().endsWith(".xml")).sorted().toList();
        }
        DocumentBuilderFactory factory = DocumentBuilderFactory.newInstance();
        factory.setFeature("http://apache.org/xml/features/disallow-doctype-decl", true);
        for (Path f : files) {
            Document doc;
            try {
                DocumentBuilder builder = factory.newDocumentBuilder();
                builder.setErrorHandler(new DefaultHandler()); // throws on fatal errors without printing them
                doc = builder.parse(f.toFile());
            } catch (SAXException e) {
                throw new AssertionError("the guest's report " + f + " is not well-formed XML: " + e.getMessage(), e);
            }
            NodeList cases = doc.getElementsByTagName("testcase");
            for (int i = 0; i < cases.getLength(); i++) {
                Element c = (Element) cases.item(i);
                Element problem = firstChild(c, "failure", "error");
                if (problem != null) {
                    String message = problem.getAttribute("message");
                    if (message.isEmpty()) {
                        message = problem.getTextContent().strip();
                    }
                    String first = message.lines().findFirst().orElse("(no message)");
                    failures.add("  " + c.getAttribute("classname") + "." + c.getAttribute("name") + ": " + first);
                } else if (firstChild(c, "skipped") == null) {
                    succeeded++;
                }
            }
        }
        return new Result(log, succeeded, failures.size(), failures);
    }

    private static Element firstChild(Element parent, String... names) {
        for (Node n = parent.getFirstChild(); n != null; n = n.getNextSibling()) {
            if (n instanceof Element e && List.of(names).contains(e.getTagName())) {
                return e;
            }
        }
        return null;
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
