package macs.ofai.learning.modules.it;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The launchers bin/ModuleManager and bin/module: read tests of the project's config files by
 * name, non-zero exit status with file, line and parameter for a broken file, and one module run
 * through the launcher (it starts its own registry on a free port) stopped by ENTER.
 */
class LauncherIT {

    @TempDir
    Path dir;

    private final List<Process> started = new ArrayList<>();

    @AfterEach
    void stop() throws InterruptedException {
        for (Process p : started) {
            p.destroyForcibly();
            p.waitFor(20, TimeUnit.SECONDS);
        }
    }

    private Process launch(int port, String... cmd) throws IOException {
        ProcessBuilder pb = new ProcessBuilder(cmd);
        pb.environment().put("JAVA_HOME", System.getProperty("java.home"));
        pb.environment().put("MACS_NO_BUILD", "1"); // never a build inside the build: the modules as packaged
        pb.environment().put("MACS_JAVA_OPTS", "-Dmacs.rmi.registryPort=" + port + " -Djava.rmi.server.hostname=127.0.0.1");
        pb.redirectErrorStream(true);
        pb.redirectOutput(dir.resolve("out-" + started.size() + ".txt").toFile());
        Process p = pb.start();
        started.add(p);
        return p;
    }

    private String output(int i) throws IOException {
        return Files.readString(dir.resolve("out-" + i + ".txt"), StandardCharsets.UTF_8);
    }

    private int runToEnd(int i, Process p) throws Exception {
        assertTrue(p.waitFor(120, TimeUnit.SECONDS), "launcher did not end: " + output(i));
        return p.exitValue();
    }

    @Test
    void readTestByNameAndBrokenFiles() throws Exception {
        Path bin = Workspace.root().resolve("bin");
        int port = ModuleProcesses.freePort();
        Process ok = launch(port, bin.resolve("module").toString(), "-r", "PartitioningModule");
        assertEquals(0, runToEnd(0, ok), output(0));
        assertTrue(output(0).contains("OK (read test)"), output(0));

        Path broken = ModuleProcesses.write(dir.resolve("broken.xml"), "<?xml version=\"1.0\"?>\n<LAModule>\n"
                + "  <Type>macs.ofai.learning.modules.PartitioningModule</Type>\n"
                + "  <RegistryHost>127.0.0.1</RegistryHost>\n  <ID>GraphPartitioner</ID>\n  <Parameters>\n"
                + "    <Parameter name=\"Part\">POST</Parameter>\n"
                + "    <Partameter name=\"Partitioner\">macs.ofai.learning.partitioning.GraphPartitioner</Parameter>\n"
                + "  </Parameters>\n</LAModule>\n");
        Process bad = launch(port, bin.resolve("ModuleManager").toString(), "-c", broken.toString());
        assertEquals(1, runToEnd(1, bad), output(1));
        assertTrue(output(1).contains(broken + " line 8"), output(1));
        assertTrue(output(1).contains("Partitioner"), output(1));

        Process unknown = launch(port, bin.resolve("module").toString(), "NoSuchConfig");
        assertEquals(2, runToEnd(2, unknown), output(2));
    }

    @Test
    void theSpecsPartitioningCommandRuns() throws Exception {
        // spec 5.4: java macs.ofai.learning.modules.PartitioningModule <location> <ID>, in the output folder
        Workspace.create(dir.resolve("ws"));
        Path out = Files.createDirectories(dir.resolve("run"));
        ProcessBuilder pb = new ProcessBuilder(ProcessHandle.current().info().command().orElseThrow(), "-cp",
                System.getProperty("java.class.path"), "macs.ofai.learning.modules.PartitioningModule",
                dir.resolve("ws/demo/applicationSpacesModules/demo").toString(), "Action A");
        pb.directory(out.toFile());
        pb.redirectErrorStream(true);
        pb.redirectOutput(dir.resolve("out-0.txt").toFile());
        Process p = pb.start();
        started.add(p);
        assertEquals(0, runToEnd(0, p), output(0));
        assertTrue(Files.exists(out.resolve("SetPartitions.txt")), output(0));
        assertTrue(Files.isDirectory(dir.resolve("ws/demo/applicationSpacesModules/demo_new")), output(0));
    }

    @Test
    void runsAModuleUntilEnter() throws Exception {
        Path bin = Workspace.root().resolve("bin");
        int port = ModuleProcesses.freePort();
        Process p = launch(port, bin.resolve("module").toString(), "PartitioningModule");
        long end = System.nanoTime() + Duration.ofSeconds(60).toNanos();
        while (!output(0).contains("bound //127.0.0.1:" + port + "/GraphPartitioner") && System.nanoTime() < end) {
            assertTrue(p.isAlive(), output(0));
            Thread.sleep(100);
        }
        assertTrue(output(0).contains("bound //"), output(0));
        p.getOutputStream().write('\n');
        p.getOutputStream().flush();
        assertEquals(0, runToEnd(0, p), output(0));
        assertTrue(output(0).contains("stopped //127.0.0.1:" + port + "/GraphPartitioner"), output(0));
    }
}
