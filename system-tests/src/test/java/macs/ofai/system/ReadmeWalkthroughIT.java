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
 * README.md's runnable sections in order, as written, in one fresh copy of the repository (so the
 * launchers build what they need themselves): the main job (its SetPartitions.txt as the README
 * shows it), the walkthrough ("Watch it learn": it ends with AffordanceQuery printing the
 * affordances of "Action A", and leaves no process behind), then the ESGM demo (the lifting
 * session's eight applications in two partitions, in the store the walkthrough left).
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

    /**
     * The ESGM demo's shell block (the first ```sh block after the heading "Perception in over
     * CORBA") as one script: each "# terminal N" command runs in the background with its input from
     * a pipe of its own (its ENTER), the next one once it is up ("bound //", or the simulator's
     * URL); "# ENTER in terminals 1 and 2, then:" waits for the simulator's session to end, then
     * presses ENTER in terminals 1 and 2 and waits for them.
     */
    static String esgmDemo(String readme) {
        int h = readme.indexOf("## Perception in over CORBA");
        assertTrue(h >= 0, "README.md has the ESGM demo");
        int open = readme.indexOf("```sh\n", h);
        int close = readme.indexOf("```", open + 6);
        StringBuilder b = new StringBuilder("cleanup() { kill $(jobs -p) 2>/dev/null || true; }\ntrap cleanup EXIT\n");
        java.util.regex.Pattern terminal = java.util.regex.Pattern.compile("#\\s*terminal (\\d)");
        for (String line : readme.substring(open + 6, close).lines().toList()) {
            java.util.regex.Matcher m = terminal.matcher(line);
            if (m.find()) {
                String n = m.group(1);
                String cmd = line.substring(0, line.indexOf('#')).strip();
                String ready = cmd.contains("EsgmSimulator") ? "corbaloc" : "bound //";
                b.append("rm -f term").append(n).append(".in; mkfifo term").append(n).append(".in\n")
                        .append(cmd).append(" < term").append(n).append(".in > term").append(n).append(".log 2>&1 &\n")
                        .append("pid").append(n).append("=$!\n")
                        .append("exec ").append(2 + Integer.parseInt(n)).append("> term").append(n).append(".in\n")
                        .append("for i in $(seq 600); do grep -q '").append(ready).append("' term").append(n)
                        .append(".log && break; kill -0 $pid").append(n).append(" || { cat term").append(n)
                        .append(".log; exit 1; }; sleep 0.2; done\n")
                        .append("echo \"terminal ").append(n).append(" is up\"\n");
            } else if (line.strip().startsWith("# ENTER in terminals 1 and 2")) {
                b.append("wait $pid3; sleep 5\n")
                        .append("echo >&3; echo >&4\n")
                        .append("wait $pid1 $pid2 || { cat term1.log term2.log; exit 1; }\n")
                        .append("cat term1.log term2.log\n");
            } else {
                b.append(line).append('\n');
            }
        }
        return b.toString();
    }

    /**
     * Runs {@code script} with bash (-euo pipefail -x) in {@code copy}, its output into {@code log};
     * fails naming {@code what} where it does not end within {@code minutes} or fails. Returns its output.
     */
    static String runAsWritten(Path copy, String script, Path log, int minutes, String what, String javaOpts)
            throws IOException, InterruptedException {
        ProcessBuilder pb = new ProcessBuilder("bash", "-euo", "pipefail", "-x", "-c", script)
                .directory(copy.toFile()).redirectErrorStream(true);
        if (javaOpts != null) {
            pb.environment().put("MACS_JAVA_OPTS", javaOpts);
        }
        pb.environment().put("JAVA_HOME", System.getProperty("java.home"));
        pb.redirectOutput(log.toFile());
        Process p = pb.start();
        boolean ended = p.waitFor(minutes, TimeUnit.MINUTES);
        String out = Files.readString(log, StandardCharsets.UTF_8);
        if (!ended) {
            p.descendants().forEach(ProcessHandle::destroyForcibly);
            p.destroyForcibly();
        }
        assertTrue(ended, what + " did not end:\n" + out);
        assertEquals(0, p.exitValue(), what + " failed:\n" + out);
        return out;
    }

    static int freePort() throws IOException {
        try (ServerSocket s = new ServerSocket(0, 1, java.net.InetAddress.getLoopbackAddress())) {
            return s.getLocalPort();
        }
    }

    /** The first command of "The two commands" (the main job), as written. */
    static String mainJob(String readme) {
        int h = readme.indexOf("## The two commands");
        int open = readme.indexOf("```sh\n", h);
        int close = readme.indexOf("```", open + 6);
        assertTrue(h >= 0 && open > h && close > open, "README.md has the two commands");
        List<String> lines = readme.substring(open + 6, close).lines().toList();
        for (int i = 0; i + 1 < lines.size(); i++) {
            if (lines.get(i).startsWith("# 1.")) {
                return lines.get(i + 1);
            }
        }
        throw new AssertionError("no command after '# 1.' in the two commands");
    }

    @Test
    void theWalkthroughEndsWithTheAffordances(@TempDir Path dir) throws Exception {
        Path copy = Repository.copy(dir.resolve("checkout"));
        // the README's runnable sections in order, in one fresh copy (issue 29, item 5): first the main job
        String readme = Files.readString(copy.resolve("README.md"), StandardCharsets.UTF_8);
        String job = runAsWritten(copy, mainJob(readme), dir.resolve("main-job.log"), 20, "the main job", null);
        List<String> demoPartitions = Files.readAllLines(copy.resolve("out/SetPartitions.txt"));
        assertEquals(List.of("ts00\t0\t0", "ts01\t0\t0", "ts02\t1\t1", "ts03\t1\t1"), demoPartitions,
                "the main job's SetPartitions.txt as the README shows it");
        String script = walkthrough(readme);
        assertTrue(script.contains("bin/affordances list"), script);
        // a registry port of its own, so that runs side by side do not meet; the commands are as written
        String out = runAsWritten(copy, script, dir.resolve("walkthrough.log"), 20, "the walkthrough",
                "-Dmacs.rmi.registryPort=" + freePort());
        // the first command builds the project (Maven through the wrapper): no JDK warning before it
        for (String o : List.of(job, out)) {
            assertTrue(!o.contains("sun.misc.Unsafe") && !o.contains("terminally deprecated"),
                    "a JDK warning in the output:\n" + o);
        }
        int list = out.lastIndexOf("+ bin/affordances list");
        assertTrue(list >= 0, out);
        List<String> rows = out.substring(list).lines().skip(1)
                .takeWhile(l -> !l.startsWith("+ ")).filter(l -> l.contains("\t")).toList();
        assertTrue(rows.size() >= 2, "a header and at least one affordance:\n" + out.substring(list));
        assertTrue(rows.stream().skip(1).anyMatch(r -> r.contains("Action A")), "affordances of Action A:\n" + rows);
        assertTrue(out.contains("deployment learning stopped"), out);
        assertTrue(Files.notExists(copy.resolve("var/run/learning.json")), "down ended the supervisor");

        // the README's next runnable section, in the same copy (issue 29, item 5): the ESGM demo after
        // the walkthrough, as written (its store already holds "Action A")
        String demo = esgmDemo(Files.readString(copy.resolve("README.md"), StandardCharsets.UTF_8));
        runAsWritten(copy, demo, dir.resolve("esgm-demo.log"), 15, "the ESGM demo after the walkthrough", null);
        List<String> partitions = Files.readAllLines(copy.resolve("out/lift/SetPartitions.txt"));
        assertEquals(8, partitions.size(), "the eight applications of the lifting session: " + partitions);
        assertEquals(2, partitions.stream().map(l -> l.split("\t")[1]).distinct().count(),
                "lifted and not lifted in two partitions: " + partitions);
    }
}
