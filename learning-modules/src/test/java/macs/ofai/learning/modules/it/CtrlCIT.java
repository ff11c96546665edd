package macs.ofai.learning.modules.it;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Ctrl-C on {@code bin/architecture up} in a terminal (issue 29, item 1): the terminal's SIGINT
 * goes to its whole foreground process group, and reached every module at once (4 of 11 "stopped"
 * lines). Each child now runs in a process group of its own: through a real pseudo-terminal
 * ({@code script}), Ctrl-C makes {@code up} stop every module in reverse order, each reported, and
 * no process of the deployment is left.
 */
class CtrlCIT {

    @TempDir
    Path dir;

    @Test
    void ctrlCInTheTerminalStopsEveryModuleInReverseOrder() throws Exception {
        boolean tools = Files.isExecutable(Path.of("/usr/bin/script")) && Files.isExecutable(Path.of("/usr/bin/setsid"));
        if (!tools && "true".equals(System.getenv("CI"))) {
            fail("CI=true: this test needs util-linux's script and setsid");
        }
        assumeTrue(tools, "needs util-linux's script (a pseudo-terminal) and setsid: skipped (package util-linux)");
        Workspace.create(dir);
        int port = ModuleProcesses.freePort();
        String up = ArchitectureCommandIT.BIN + " up " + dir.resolve("config/deployments/learning.xml");
        ProcessBuilder pb = new ProcessBuilder("script", "-qfec", up, "/dev/null");
        pb.directory(dir.toFile());
        pb.environment().put("MACS_CLASSPATH", System.getProperty("java.class.path"));
        pb.environment().put("MACS_NO_BUILD", "1");
        pb.environment().put("MACS_JAVA_OPTS", "-Dmacs.rmi.registryPort=" + port
                + " -Dmacs.child.jvmOptions=-Xmx256m,-XX:TieredStopAtLevel=1,-XX:+UseSerialGC");
        Path log = dir.resolve("terminal.log");
        pb.redirectErrorStream(true);
        pb.redirectOutput(log.toFile());
        Process terminal = pb.start();
        try {
            ArchitectureCommandIT.awaitUp(log, terminal);
            List<Long> pids = new ArrayList<>();
            List<String> started = new ArrayList<>();
            Matcher m = Pattern.compile("(?m)^\\s+up\\s+(\\S+) \\(.*process (\\d+)\\)").matcher(Files.readString(log));
            while (m.find()) {
                started.add(m.group(1));
                pids.add(Long.parseLong(m.group(2)));
            }
            assertTrue(started.size() >= 10, "the modules started: " + started);
            // Ctrl-C, typed into the terminal: the pty's line discipline turns it into SIGINT
            OutputStream keys = terminal.getOutputStream();
            keys.write(3);
            keys.flush();
            assertTrue(terminal.waitFor(300, TimeUnit.SECONDS), "up did not end after Ctrl-C:\n" + Files.readString(log));
            String text = Files.readString(log, StandardCharsets.UTF_8);
            List<String> stopped = new ArrayList<>();
            Matcher s = Pattern.compile("(?m)^(?:\\^C)?\\s*stopped (\\S+)").matcher(text);
            while (s.find()) {
                stopped.add(s.group(1));
            }
            List<String> reverse = new ArrayList<>(started);
            Collections.reverse(reverse);
            assertEquals(reverse, stopped, "every module reported stopped, in reverse order:\n" + text);
            for (long pid : pids) {
                ModuleProcesses.await("process " + pid + " to end", Duration.ofSeconds(30),
                        () -> ProcessHandle.of(pid).map(h -> !h.isAlive()).orElse(true));
            }
            System.out.println("CtrlCIT: Ctrl-C through a pseudo-terminal stopped " + stopped.size()
                    + " processes in reverse order: " + stopped);
        } finally {
            terminal.destroyForcibly();
        }
    }
}
