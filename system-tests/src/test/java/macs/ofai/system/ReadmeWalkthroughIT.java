package macs.ofai.system;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.net.ServerSocket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * README.md's walkthrough ("Watch it learn"), run as written, in a fresh copy of the repository
 * (so the launchers build what they need themselves): it ends with AffordanceQuery printing the
 * affordances of "Action A", and leaves no process behind.
 */
class ReadmeWalkthroughIT {

    /** The shell block between the walkthrough markers of README.md. */
    static String walkthrough(String readme) {
        int a = readme.indexOf("<!-- walkthrough");
        int b = readme.indexOf("<!-- end walkthrough -->");
        assertTrue(a >= 0 && b > a, "README.md has the walkthrough markers");
        String block = readme.substring(a, b);
        int open = block.indexOf("```sh\n");
        int close = block.indexOf("```", open + 6);
        assertTrue(open >= 0 && close > open, "the walkthrough is a ```sh block");
        return block.substring(open + 6, close);
    }

    static int freePort() throws IOException {
        try (ServerSocket s = new ServerSocket(0, 1, java.net.InetAddress.getLoopbackAddress())) {
            return s.getLocalPort();
        }
    }

    @Test
    void theWalkthroughEndsWithTheAffordances(@TempDir Path dir) throws Exception {
        Path copy = Repository.copy(dir.resolve("checkout"));
        String script = walkthrough(Files.readString(copy.resolve("README.md"), StandardCharsets.UTF_8));
        assertTrue(script.contains("bin/affordances list"), script);
        ProcessBuilder pb = new ProcessBuilder("bash", "-euo", "pipefail", "-x", "-c", script)
                .directory(copy.toFile()).redirectErrorStream(true);
        // a registry port of its own, so that runs side by side do not meet; the commands are as written
        pb.environment().put("MACS_JAVA_OPTS", "-Dmacs.rmi.registryPort=" + freePort());
        pb.environment().put("JAVA_HOME", System.getProperty("java.home"));
        Path log = dir.resolve("walkthrough.log");
        pb.redirectOutput(log.toFile());
        Process p = pb.start();
        boolean ended = p.waitFor(20, TimeUnit.MINUTES);
        String out = Files.readString(log, StandardCharsets.UTF_8);
        if (!ended) {
            p.descendants().forEach(ProcessHandle::destroyForcibly);
            p.destroyForcibly();
        }
        assertTrue(ended, "the walkthrough did not end:\n" + out);
        assertEquals(0, p.exitValue(), "the walkthrough failed:\n" + out);
        // the first command builds the project (Maven through the wrapper): no JDK warning before it
        assertTrue(!out.contains("sun.misc.Unsafe") && !out.contains("terminally deprecated"),
                "a JDK warning in the walkthrough's output:\n" + out);
        int list = out.lastIndexOf("+ bin/affordances list");
        assertTrue(list >= 0, out);
        List<String> rows = out.substring(list).lines().skip(1)
                .takeWhile(l -> !l.startsWith("+ ")).filter(l -> l.contains("\t")).toList();
        assertTrue(rows.size() >= 2, "a header and at least one affordance:\n" + out.substring(list));
        assertTrue(rows.stream().skip(1).anyMatch(r -> r.contains("Action A")), "affordances of Action A:\n" + rows);
        assertTrue(out.contains("deployment learning stopped"), out);
        assertTrue(Files.notExists(copy.resolve("var/run/learning.json")), "down ended the supervisor");
    }
}
