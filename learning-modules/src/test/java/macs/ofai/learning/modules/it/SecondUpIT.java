package macs.ofai.learning.modules.it;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * One supervisor per deployment from the first instant (issue 29): a second {@code bin/architecture
 * up} started 0.2, 1 or 5 s after the first (while it is still starting its modules, or after) is
 * refused, naming the first's process, and leaves the first's state alone; {@code down} then stops
 * the first, and no process of the deployment is left.
 */
class SecondUpIT {

    @ParameterizedTest(name = "{0} ms apart")
    @ValueSource(ints = {200, 1000, 5000})
    void aSecondUpIsRefusedNamingTheFirst(int apartMillis, @TempDir Path dir) throws Exception {
        Workspace.create(dir);
        int port = ModuleProcesses.freePort();
        Path firstLog = dir.resolve("first.log");
        Path secondLog = dir.resolve("second.log");
        Process first = ArchitectureCommandIT.start(dir, port, firstLog, "up");
        List<Long> children = List.of();
        try {
            Thread.sleep(apartMillis);
            Process second = ArchitectureCommandIT.start(dir, port, secondLog, "up");
            assertTrue(second.waitFor(120, TimeUnit.SECONDS), "the second up did not end");
            String refused = Files.readString(secondLog, StandardCharsets.UTF_8);
            assertNotEquals(0, second.exitValue(), refused);
            assertTrue(refused.contains("already up or starting (process " + first.pid() + " "), refused);
            assertTrue(!refused.contains("starting ApplicationSpacesModule") && !refused.contains("  started "),
                    "the second started nothing:\n" + refused);
            ArchitectureCommandIT.awaitUp(firstLog, first);
            var status = ArchitectureCommandIT.status(dir, port);
            assertEquals(first.pid(), ((java.util.Map<?, ?>) status.get("deployment")).get("supervisor"),
                    "status finds the first supervisor");
            children = ArchitectureCommandIT.pids(status);
            assertTrue(children.size() >= 10, "every module has a process: " + children);
            for (long pid : children) {
                assertTrue(ProcessHandle.of(pid).map(ProcessHandle::isAlive).orElse(false), "module process " + pid);
            }
            String down = ArchitectureCommandIT.run(dir, port, "down");
            assertTrue(first.waitFor(180, TimeUnit.SECONDS), "the first up did not stop on down:\n" + down);
        } finally {
            if (first.isAlive()) {
                first.destroy();
                first.waitFor(180, TimeUnit.SECONDS);
            }
        }
        for (long pid : children) {
            assertTrue(ProcessHandle.of(pid).map(h -> !h.isAlive()).orElse(true), "process " + pid + " outlived down");
        }
        assertTrue(Files.notExists(dir.resolve("var/run/learning.json")), "the state file is removed");
    }
}
