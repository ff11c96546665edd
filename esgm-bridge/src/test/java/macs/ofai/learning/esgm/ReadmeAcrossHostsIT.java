package macs.ofai.learning.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.modules.it.Workspace;

/**
 * The README's "Across hosts" block, word for word (issue 29, item 2): three network namespaces
 * with the addresses the shipped {@code config/deployments/lab.xml} names (10.0.0.2 learner,
 * .3 robot, .4 planner), and each command of the block run on the host its comment names, in a
 * copy of the checkout's config: {@code certs}, {@code up --host learner}, {@code up --host
 * robot}, {@code status --until lift --tls}, {@code bin/affordances --tls ... behaviours}. Every
 * one succeeds with no file edited: RegistryHost, TLS parameters and the other hosts' URLs come
 * from the deployment.
 */
class ReadmeAcrossHostsIT {

    /** One command of the block and the host it runs on. */
    record Step(String command, String host, boolean background) {
    }

    static List<Step> steps(String readme) {
        int a = readme.indexOf("<!-- across-hosts");
        int b = readme.indexOf("<!-- end across-hosts -->");
        assertTrue(a >= 0 && b > a, "README.md has the across-hosts markers");
        String block = readme.substring(a, b);
        block = block.substring(block.indexOf("```sh\n") + 6, block.lastIndexOf("```"));
        List<Step> out = new ArrayList<>();
        Pattern on = Pattern.compile("#\\s*on the (\\w+)");
        for (String line : block.lines().toList()) {
            String command = line.contains("#") ? line.substring(0, line.indexOf('#')).strip() : line.strip();
            if (command.isEmpty()) {
                continue; // a comment: copying the folders is nothing on one file system
            }
            Matcher m = on.matcher(line);
            assertTrue(m.find(), "the line names no host: " + line);
            boolean background = command.endsWith("&");
            out.add(new Step(background ? command.substring(0, command.length() - 1).strip() : command, m.group(1),
                    background));
        }
        return out;
    }

    /** A command of the block, running in its host's namespace. */
    private static final class Running implements AutoCloseable {
        final Process process;
        final StringBuilder output = new StringBuilder();

        Running(NetworkNamespaces net, Path dir, Step s) throws IOException {
            List<String> cmd = new ArrayList<>(net.in(s.host()));
            cmd.addAll(List.of("bash", "-euo", "pipefail", "-c", s.command()));
            ProcessBuilder pb = new ProcessBuilder(cmd).directory(dir.toFile()).redirectErrorStream(true);
            pb.environment().put("MACS_CLASSPATH", System.getProperty("surefire.test.class.path",
                    System.getProperty("java.class.path")));
            pb.environment().put("MACS_NO_BUILD", "1");
            pb.environment().put("JAVA_HOME", System.getProperty("java.home"));
            pb.environment().put("MACS_JAVA_OPTS", "-Dmacs.child.jvmOptions=-Xmx256m,-XX:TieredStopAtLevel=1,"
                    + "-XX:+UseSerialGC");
            process = pb.start();
            Thread t = new Thread(() -> {
                try (BufferedReader r = new BufferedReader(new InputStreamReader(process.getInputStream(),
                        StandardCharsets.UTF_8))) {
                    for (String l; (l = r.readLine()) != null; ) {
                        synchronized (output) {
                            output.append(l).append('\n');
                        }
                    }
                } catch (IOException e) {
                    // gone
                }
            });
            t.setDaemon(true);
            t.start();
        }

        String output() {
            synchronized (output) {
                return output.toString();
            }
        }

        void awaitOutput(String text, long seconds) throws InterruptedException {
            long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(seconds);
            while (!output().contains(text)) {
                assertTrue(process.isAlive(), "ended before '" + text + "':\n" + output());
                assertTrue(System.nanoTime() < end, "no '" + text + "' within " + seconds + " s:\n" + output());
                Thread.sleep(200);
            }
        }

        @Override
        public void close() throws InterruptedException {
            process.destroy(); // SIGTERM: up stops its host's part
            if (!process.waitFor(180, TimeUnit.SECONDS)) {
                process.descendants().forEach(ProcessHandle::destroyForcibly);
                process.destroyForcibly();
            }
        }
    }

    @Test
    @Timeout(1200)
    void theBlockRunsAsWrittenOnThreeHosts(@TempDir Path dir) throws Exception {
        String why = NetworkNamespaces.unavailable();
        ExternalTools.require(why == null, "network namespaces (" + why + "; they need root)", "iproute2");
        Path root = Workspace.root();
        List<Step> steps = steps(Files.readString(root.resolve("README.md"), StandardCharsets.UTF_8));
        assertEquals(List.of("learner", "learner", "robot", "planner", "planner"),
                steps.stream().map(Step::host).toList(), "the block's hosts: " + steps);
        // a copy of the checkout as the commands see it: config/ (lab.xml as shipped), dtd/, demo/, bin/
        Workspace.create(dir);
        Files.createSymbolicLink(dir.resolve("bin"), root.resolve("bin"));
        byte[] shipped = Files.readAllBytes(root.resolve("config/deployments/lab.xml"));
        List<Running> ups = new ArrayList<>();
        try (NetworkNamespaces net = NetworkNamespaces.onSubnet("10.0.0.", "learner", "robot", "planner")) {
            assertEquals("10.0.0.2", net.host("learner").address());
            for (Step s : steps) {
                Running r = new Running(net, dir, s);
                if (s.background()) {
                    ups.add(r);
                    r.awaitOutput(" is up; ENTER", 400);
                    assertTrue(r.output().contains("lab.xml --host " + s.host() + "` stops it"),
                            "the banner names the down that finds this host's part:\n" + r.output());
                    System.out.println("ReadmeAcrossHostsIT: " + s.host() + "$ " + s.command() + "\n"
                            + r.output().lines().filter(l -> l.startsWith("  up ")).reduce("", (x, y) -> x + y + "\n"));
                    continue;
                }
                assertTrue(r.process.waitFor(500, TimeUnit.SECONDS), s + " did not end:\n" + r.output());
                String out = r.output();
                assertEquals(0, r.process.exitValue(), s.host() + "$ " + s.command() + "\n" + out
                        + ups.stream().map(u -> "\n----- up\n" + u.output()).reduce("", String::concat));
                System.out.println("ReadmeAcrossHostsIT: " + s.host() + "$ " + s.command() + "\n" + out.strip());
                if (s.command().contains("bin/affordances")) {
                    assertTrue(out.contains("lift"), "the planner sees the behaviour learned on the learner:\n" + out);
                }
                if (s.command().contains("status")) {
                    assertFalse(out.contains(" down "), "every module is up, asked from the planner:\n" + out);
                    assertTrue(out.contains("BehaviourMonitoringModule") && out.contains("10.0.0.3"), out);
                }
            }
            assertTrue(java.util.Arrays.equals(shipped, Files.readAllBytes(dir.resolve("config/deployments/lab.xml"))),
                    "lab.xml was edited");
        } finally {
            // SIGTERM to every host's up at once: each stops its own part
            for (Running u : ups) {
                u.process.destroy();
            }
            for (Running u : ups) {
                u.close();
            }
        }
    }
}
